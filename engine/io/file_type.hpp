// What kind of file a stat() mode is, for messages: "a directory", "a FIFO (named pipe)", ...
// Internal to engine/io (input_file.cpp, output_file.cpp).
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <string>
#include <system_error>

namespace riemlab::io::detail {

inline const char* file_type_name(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The system's text for an errno value ("No such file or directory").
inline std::string os_reason(int error) { return std::generic_category().message(error); }

}  // namespace riemlab::io::detail
