// The error of the file layer (engine/io: input_file, output_file, assets, and the JSON and CSV
// readers built on them).
#pragma once

#include "engine/errors.hpp"

namespace riemlab {

// A file that cannot be read or written, or may not be (an output that is also an input, a
// device given as an output, an input over its size limit). what() names the file and the reason.
struct FileError : Error {
  using Error::Error;
};

}  // namespace riemlab
