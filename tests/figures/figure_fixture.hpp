// Test support for the figures: each figure built from its scene file in assets/figures and drawn
// headlessly (OSMesa) at a small size, once per test process; and pixel helpers.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figure_renderer.hpp"
#include "scenes/figures/figures.hpp"
#include "render/image.hpp"

namespace riemlab::figures::test {

// Test pictures are 256 pixels high, at the figure's own aspect (256 wide per panel for Fig. 3's
// 2:1): small enough to stay fast, large enough for markers and lines several pixels wide (sizes
// are designed at 1024 and scaled by 1/4).
inline constexpr int kPanelSize = 256;

inline int test_width(const Figure& f) { return static_cast<int>(std::lround(kPanelSize * f.aspect)); }

inline FigureRenderer& renderer() {
  static FigureRenderer r;
  return r;
}

inline Figure build(std::string_view name) {
  const FigureEntry* entry = find_figure(name);
  if (!entry) throw std::runtime_error("no figure " + std::string(name));
  const json::Value config = load_figure_config(default_figure_dir(), name);
  return build_figure(*entry, config, std::string(name));
}

struct Rendered {
  Figure figure;
  render::Image image;
  int width() const { return image.width; }
  int height() const { return image.height; }
};

// The figure built and drawn at (256 * aspect) x 256, cached for the process.
inline const Rendered& rendered(const std::string& name) {
  static std::map<std::string, Rendered> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Figure f = build(name);
    render::Image image = renderer().draw(f, test_width(f), kPanelSize);
    it = cache.emplace(name, Rendered{std::move(f), std::move(image)}).first;
  }
  return it->second;
}

// Where a world point of panel `panel` lands in the whole picture (pixel centre coordinates).
inline Eigen::Vector2d project(const Rendered& r, int panel, const Eigen::Vector3d& world) {
  const int count = static_cast<int>(r.figure.panels.size());
  const PanelRect rect = panel_rect(count, panel, r.width(), r.height());
  const render::Camera camera = fitted_for(r.figure.panels[panel], rect.viewport, r.height()).camera;
  const std::optional<Eigen::Vector2d> p = camera.project(world, rect.viewport);
  if (!p) throw std::runtime_error("point behind the camera");
  return *p + Eigen::Vector2d(rect.x, 0);
}

inline Eigen::Vector3i rgb_at(const render::Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2]};
}

// Largest channel difference (0..255) between a pixel and a colour in [0, 1].
inline int colour_distance(const render::Image& image, int x, int y, const Eigen::Vector4f& rgba) {
  const Eigen::Vector3i expected = (rgba.head<3>() * 255.0f).array().round().cast<int>();
  return (rgb_at(image, x, y) - expected).cwiseAbs().maxCoeff();
}

// The smallest colour distance to `colour` within `radius` pixels of `at`.
inline int nearest_colour_distance(const render::Image& image, const Eigen::Vector2d& at,
                                   const Eigen::Vector4f& colour, int radius) {
  int best = 256;
  const int cx = static_cast<int>(at.x()), cy = static_cast<int>(at.y());
  for (int y = cy - radius; y <= cy + radius; ++y)
    for (int x = cx - radius; x <= cx + radius; ++x)
      if (x >= 0 && y >= 0 && x < image.width && y < image.height)
        best = std::min(best, colour_distance(image, x, y, colour));
  return best;
}

}  // namespace riemlab::figures::test
