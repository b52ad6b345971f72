// riemlab::json, files: reading a whole text file, and writing one atomically (a temporary file,
// fsync, rename), so that a reader never sees half a file. Errors are IoError with the path and
// the system's reason.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "engine/io/json.hpp"

namespace riemlab::json {

namespace {

std::string os_reason(int error) { return std::generic_category().message(error); }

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

std::string read_text_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open '" + path + "' for reading: " + os_reason(errno));
  // Read in chunks into a buffer sized from fstat; the size is only a hint (files can change).
  struct stat info {};
  const bool sized = ::fstat(fd, &info) == 0 && info.st_size > 0;
  std::string text(sized ? static_cast<std::size_t>(info.st_size) + 1 : std::size_t{1} << 16, '\0');
  std::size_t used = 0;
  while (true) {
    if (used == text.size()) text.resize(2 * text.size());
    const ssize_t n = ::read(fd, text.data() + used, text.size() - used);
    if (n > 0) {
      used += static_cast<std::size_t>(n);
    } else if (n == 0) {
      break;
    } else if (errno != EINTR) {
      const int error = errno;
      ::close(fd);
      throw IoError("cannot read '" + path + "': " + os_reason(error));
    }
  }
  ::close(fd);
  text.resize(used);
  return text;
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError("cannot open '" + temporary + "' for writing: " + os_reason(errno));
  int error = write_all(fd, contents);
  if (error == 0 && ::fsync(fd) != 0) error = errno;  // on disk before it takes the final name
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    throw IoError("cannot write '" + temporary + "': " + os_reason(error));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    error = errno;
    ::unlink(temporary.c_str());
    throw IoError("cannot rename '" + temporary + "' to '" + path + "': " + os_reason(error));
  }
}

}  // namespace riemlab::json
