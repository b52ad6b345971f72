// One OSMesa context per test process (made on first use), and small pixel helpers.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "render/image.hpp"
#include "render/osmesa_context.hpp"

namespace riemlab::test {

inline render::OsmesaContext& gl_context() {
  static render::OsmesaContext context;
  context.make_current();
  return context;
}

inline Eigen::Vector3i rgb_at(const render::Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

// Largest channel difference between a pixel and a colour given in [0, 1].
inline int colour_distance(const render::Image& image, int x, int y, const Eigen::Vector3f& rgb) {
  const Eigen::Vector3i expected = (rgb * 255.0f).array().round().cast<int>();
  return (rgb_at(image, x, y) - expected).cwiseAbs().maxCoeff();
}

}  // namespace riemlab::test
