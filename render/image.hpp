// Pixels read back from a framebuffer, and PNG files written from them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace riemlab::render {

// 8-bit RGBA, rows top-down (row 0 is the top of the picture, unlike GL's bottom-up order).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// One float per pixel, rows top-down.
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;

  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

// PNG bytes of `image` (libpng, the "up" row filter at zlib level 2: render/png_encoder.hpp).
std::vector<std::uint8_t> encode_png(const Image& image);

// Writes `image` as PNG to `path` atomically (io::OutputFile, engine/io/output_file.hpp): into a
// unique temporary file beside it, flushed to disk, then renamed, so a file at `path` is always
// complete. Refuses a path that is a symbolic link, a device, a FIFO or a folder. Throws
// FileError ("cannot write PATH: REASON", engine/io/file_error.hpp).
void write_png(const std::filesystem::path& path, const Image& image);

}  // namespace riemlab::render
