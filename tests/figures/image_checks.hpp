// Whole-picture checks shared by the figure tests: blankness, clipping, golden comparison.
#pragma once

#include <cstdint>
#include <set>
#include <string>

#include "render/image.hpp"

namespace riemlab::figures::test {

// Number of distinct RGB colours.
inline int distinct_colours(const render::Image& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    colours.insert(image.rgba[i] << 16 | image.rgba[i + 1] << 8 | image.rgba[i + 2]);
  return static_cast<int>(colours.size());
}

inline bool is_white(const render::Image& image, int x, int y, int tolerance = 2) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] >= 255 - tolerance && p[1] >= 255 - tolerance && p[2] >= 255 - tolerance;
}

// Share of pixels that are not the white background.
inline double drawn_share(const render::Image& image) {
  long drawn = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) drawn += !is_white(image, x, y);
  return static_cast<double>(drawn) / (static_cast<double>(image.width) * image.height);
}

// Pixels of the outermost `margin` rows and columns that are not background: anything there is
// a drawing cut by the picture's edge.
inline int drawn_on_border(const render::Image& image, int margin = 1) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool border = x < margin || y < margin || x >= image.width - margin ||
                          y >= image.height - margin;
      if (border && !is_white(image, x, y)) ++count;
    }
  return count;
}

struct ImageDifference {
  bool same_size = false;
  long differing = 0;     // pixels with some channel differing by more than the tolerance
  double share = 0.0;     // differing / all pixels
  int largest = 0;        // largest channel difference anywhere
};

inline ImageDifference compare_images(const render::Image& a, const render::Image& b,
                                      int tolerance) {
  ImageDifference d;
  d.same_size = a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size();
  if (!d.same_size) return d;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    d.largest = std::max(d.largest, worst);
    d.differing += worst > tolerance;
  }
  d.share = static_cast<double>(d.differing) / static_cast<double>(a.rgba.size() / 4);
  return d;
}

}  // namespace riemlab::figures::test
