#include "engine/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "engine/io/file_error.hpp"
#include "engine/io/file_type.hpp"

namespace riemlab::io {

namespace {

namespace fs = std::filesystem;
using detail::file_type_name;
using detail::os_reason;

FileError cannot_write(const std::string& path, const std::string& why) {
  return FileError("cannot write " + path + ": " + why);
}

// The folder a file `path` is created in ("." for a bare name).
std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// stat() of an existing file, following symbolic links; nothing if it does not exist.
std::optional<struct stat> existing(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  return info;
}

// The absolute, normalised name of a file that may not exist yet, symbolic links of its folders
// resolved where possible.
fs::path canonical_name(const std::string& path) {
  std::error_code error;
  fs::path name = fs::weakly_canonical(path, error);
  if (error) name = fs::absolute(path, error).lexically_normal();
  return name;
}

bool same_file(const std::string& a, const std::string& b) {
  const auto sa = existing(a), sb = existing(b);
  if (sa && sb) return sa->st_dev == sb->st_dev && sa->st_ino == sb->st_ino;
  if (sa || sb) return false;  // one exists, the other does not
  return canonical_name(a) == canonical_name(b);
}

// The permissions the final file gets: those of the file it replaces, or those of a new file
// (0666 less the umask). mkstemp() itself creates the temporary file readable by its owner only.
mode_t permissions_for(const std::string& path) {
  if (const auto info = existing(path)) return info->st_mode & 07777;
  const mode_t mask = ::umask(0);  // the only way to read the umask is to set it; restored at once
  ::umask(mask);
  return 0666 & ~mask;
}

// Writes all of `data`, retrying after partial writes and signals. Returns 0 or an errno value.
int write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

void check_output(const std::string& path) {
  if (path.empty()) throw FileError("cannot write an output with an empty name");
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISREG(info.st_mode)) {
      if (::access(folder_of(path).c_str(), W_OK | X_OK) != 0)
        throw cannot_write(path, os_reason(errno));
      return;
    }
    const std::string type = file_type_name(info.st_mode);
    throw cannot_write(path, "it is " + type +
                                 ", not a regular file, and riemlab replaces only regular files");
  }
  if (errno != ENOENT) throw cannot_write(path, os_reason(errno));
  // A new file: its folder must exist and take new files.
  const std::string folder = folder_of(path);
  struct stat folder_info {};
  if (::stat(folder.c_str(), &folder_info) != 0) throw cannot_write(path, os_reason(errno));
  if (!S_ISDIR(folder_info.st_mode)) throw cannot_write(path, os_reason(ENOTDIR));
  if (::access(folder.c_str(), W_OK | X_OK) != 0) throw cannot_write(path, os_reason(errno));
}

void check_outputs(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& out = outputs[i];
    check_output(out.path);
    for (const NamedFile& in : inputs) {
      if (same_file(out.path, in.path))
        throw cannot_write(out.path, "it is " + in.role + " (" + in.path +
                                         "), which this command reads; choose another name for " +
                                         out.role);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (same_file(out.path, outputs[j].path))
        throw cannot_write(out.path, "it is given for both " + outputs[j].role + " and " +
                                         out.role + "; each output needs its own name");
    }
  }
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  check_output(path_);
  const mode_t mode = permissions_for(path_);
  temporary_ = path_ + ".tmp.XXXXXX";  // beside the final name: the rename stays on one file system
  fd_ = ::mkostemp(temporary_.data(), O_CLOEXEC);
  if (fd_ < 0) {
    const int error = errno;
    temporary_.clear();
    fail(error);
  }
  if (::fchmod(fd_, mode) != 0) fail(errno);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void OutputFile::fail(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  throw cannot_write(path_, os_reason(error));
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) throw std::logic_error("OutputFile::write after finish() of " + path_);
  if (const int error = write_all(fd_, bytes)) fail(error);
}

void OutputFile::finish() {
  if (fd_ < 0) return;
  // On disk before it takes the final name: after a crash the final name holds the old file or
  // the complete new one. A full disk may only show here (or in close()).
  if (::fsync(fd_) != 0) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(errno);
}

void OutputFile::commit() {
  finish();
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) fail(errno);
  committed_ = true;
  // The rename is durable once the folder's entry is on disk. Some file systems cannot fsync a
  // folder; the file is complete either way, so a failure here is not an error.
  const int folder = ::open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0) {
    (void)::fsync(folder);
    ::close(folder);
  }
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  OutputFile out(path);
  out.write(contents);
  out.commit();
}

}  // namespace riemlab::io
