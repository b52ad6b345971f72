// Reading an input file whole, with a size limit checked before anything is read, so that a
// huge file, a device (/dev/zero) or a FIFO is refused at once instead of filling the memory or
// blocking forever. Every file the program reads goes through read_input_file().
#pragma once

#include <cstddef>
#include <string>

#include "engine/io/file_error.hpp"

namespace riemlab::io {

// The size limits, by kind of file (docs/commands.md lists them). Each is far above what the
// program's own files need (the largest, the reference statistics, is 0.4 MB; the bundled
// demonstrations 0.3 MB) and low enough that parsing a file at the limit stays well under 1 GB.
inline constexpr std::size_t kMaxJsonBytes = std::size_t{16} << 20;  // scenes, figure configs,
                                                                     // GUI events, reference data
inline constexpr std::size_t kMaxCsvBytes = std::size_t{64} << 20;   // demonstrations

// The whole contents of the regular file at `path`, at most `max_bytes` long. Throws FileError
// (engine/errors.hpp) naming the path and the reason: "cannot read PATH: No such file or
// directory", "... it is a character device, not a regular file", "... it has 20000000 bytes,
// more than the 16 MiB allowed for a JSON file". The file is opened without blocking, so a FIFO
// is refused instead of waiting for a writer.
std::string read_input_file(const std::string& path, std::size_t max_bytes,
                            const char* kind = "an input file");

// "16 MiB", "512 KiB", "100 bytes": a size limit for messages.
std::string describe_size(std::size_t bytes);

}  // namespace riemlab::io
