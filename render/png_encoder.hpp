// PNG encoding with libpng: 8-bit RGBA, one fixed row filter and a fast zlib level instead of a
// search over all filters at the default level. For a rendered 1024x1024 frame (smooth shading on
// a flat background) the "up" filter at zlib level 2 gives files as small as stb_image_write's
// search and encodes several times faster (bench/bench_render.cpp, BM_RenderPngEncode1024).
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.hpp"

namespace riemlab::render {

struct PngSettings {
  int zlib_level = 2;   // 0 (store) .. 9 (smallest)
  bool up_filter = true;  // every row filtered with "up"; false: no filter
};

// The PNG bytes of `image` (rows top-down). Throws std::invalid_argument if the image's size does
// not match its pixels, std::runtime_error naming libpng's message if libpng fails.
std::vector<std::uint8_t> encode_png_with(const Image& image, const PngSettings& settings);

}  // namespace riemlab::render
