// One headless context per test process (made on first use, by the backend RIEMLAB_HEADLESS asks
// for or the default one: render/headless_context.hpp), and small pixel helpers.
#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "render/headless_context.hpp"
#include "render/image.hpp"

namespace riemlab::test {

inline render::GlContext& gl_context() {
  static const std::unique_ptr<render::GlContext> context = render::make_headless_context();
  context->make_current();
  return *context;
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
