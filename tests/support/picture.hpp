// A PNG read back as RGB for the tests that look at what the program drew (the explorer's
// screenshots, `riemlab show`'s figures).
#pragma once

#include <catch2/catch.hpp>

#include <stb_image.h>

#include <cstddef>
#include <filesystem>
#include <vector>

namespace riemlab::test {

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

// Fails the test (naming the file and stb's reason) if it cannot be read.
inline Picture read_png(const std::filesystem::path& path) {
  Picture p;
  int channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &p.width, &p.height, &channels, 3);
  if (data == nullptr) FAIL("cannot read " << path << ": " << stbi_failure_reason());
  p.rgb.assign(data, data + static_cast<std::size_t>(p.width) * p.height * 3);
  stbi_image_free(data);
  return p;
}

}  // namespace riemlab::test
