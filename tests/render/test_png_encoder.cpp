// PNG encoding with libpng (render/png_encoder.hpp): what is decoded is what was encoded, for
// pictures of every kind of content (flat, smooth, noise, transparent), at every zlib level, for
// both filters; and bad input is refused with its size or level named.
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <cstdint>
#include <random>
#include <vector>

#include "render/image.hpp"
#include "render/png_encoder.hpp"

using namespace riemlab;

namespace {

render::Image decode(const std::vector<std::uint8_t>& png) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h,
                                              &channels, 4);
  REQUIRE(data != nullptr);
  render::Image image{w, h, std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

// A picture with a flat background, a smooth gradient, noise and translucent pixels.
render::Image test_picture(int w, int h, unsigned seed) {
  render::Image image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      if (x < w / 3) {
        p[0] = p[1] = p[2] = 255;
        p[3] = 255;
      } else if (x < 2 * w / 3) {
        p[0] = static_cast<std::uint8_t>(x * 255 / w);
        p[1] = static_cast<std::uint8_t>(y * 255 / h);
        p[2] = 128;
        p[3] = 255;
      } else {
        for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(byte(rng));
      }
    }
  }
  return image;
}

}  // namespace

TEST_CASE("a PNG decodes to the pixels encoded, at every level and filter", "[render][png]") {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{3, 7}, std::pair{64, 48}, std::pair{257, 31}}) {
    const render::Image picture = test_picture(w, h, static_cast<unsigned>(w * 31 + h));
    for (int level = 0; level <= 9; ++level) {
      for (bool up : {true, false}) {
        INFO(w << "x" << h << ", level " << level << (up ? ", up" : ", none"));
        const render::Image back = decode(render::encode_png_with(picture, {level, up}));
        CHECK(back.width == w);
        CHECK(back.height == h);
        CHECK(back.rgba == picture.rgba);
      }
    }
  }
  // The default (what write_png and riemlab figures use).
  const render::Image picture = test_picture(100, 80, 5);
  CHECK(decode(render::encode_png(picture)).rgba == picture.rgba);
}

TEST_CASE("a higher zlib level does not make the file larger", "[render][png]") {
  const render::Image picture = test_picture(256, 256, 9);
  const std::size_t stored = render::encode_png_with(picture, {0, true}).size();
  const std::size_t fast = render::encode_png_with(picture, {2, true}).size();
  const std::size_t best = render::encode_png_with(picture, {9, true}).size();
  CHECK(fast < stored);
  CHECK(best <= fast);
}

TEST_CASE("bad pictures and levels are refused with the value named", "[render][png]") {
  const render::Image wrong{4, 4, std::vector<std::uint8_t>(10)};
  CHECK_THROWS_WITH(render::encode_png(wrong), Catch::Contains("4x4") && Catch::Contains("10 bytes"));
  const render::Image empty{0, 5, {}};
  CHECK_THROWS_WITH(render::encode_png(empty), Catch::Contains("0x5"));
  const render::Image picture = test_picture(4, 4, 1);
  CHECK_THROWS_WITH(render::encode_png_with(picture, {10, true}), Catch::Contains("got 10"));
  CHECK_THROWS_WITH(render::encode_png_with(picture, {-1, true}), Catch::Contains("got -1"));
}
