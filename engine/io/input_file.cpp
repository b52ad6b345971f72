#include "engine/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "engine/io/file_error.hpp"
#include "engine/io/file_type.hpp"

namespace riemlab::io {

namespace {

using detail::file_type_name;
using detail::os_reason;

// Closes the descriptor on every way out of read_input_file.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string describe_size(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (std::size_t{1} << 10) && bytes % (std::size_t{1} << 10) == 0)
    return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string read_input_file(const std::string& path, std::size_t max_bytes, const char* kind) {
  const auto fail = [&](const std::string& why) -> FileError {
    return FileError("cannot read " + path + ": " + why);
  };
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer (for ever). It has
  // no effect on reading a regular file, the only kind read below.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) throw fail(os_reason(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw fail(os_reason(errno));
  if (!S_ISREG(info.st_mode))
    throw fail(std::string("it is ") + file_type_name(info.st_mode) + ", not a regular file");
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size > max_bytes)
    throw fail("it has " + std::to_string(size) + " bytes, more than the " +
               describe_size(max_bytes) + " allowed for " + kind);

  // The size is a hint (some regular files, like those under /proc, report 0; a file can grow
  // while it is read): read until the end, but never more than one byte past the limit.
  std::string text(size + 1, '\0');
  std::size_t used = 0;
  while (true) {
    if (used == text.size()) {
      if (text.size() > max_bytes) break;
      text.resize(std::min(max_bytes + 1, 2 * text.size() + 4096));
    }
    const ssize_t n = ::read(file.fd, text.data() + used, text.size() - used);
    if (n > 0) {
      used += static_cast<std::size_t>(n);
    } else if (n == 0) {
      break;
    } else if (errno != EINTR) {
      throw fail(os_reason(errno));
    }
  }
  if (used > max_bytes)
    throw fail("it has more than the " + describe_size(max_bytes) + " allowed for " + kind);
  text.resize(used);
  return text;
}

}  // namespace riemlab::io
