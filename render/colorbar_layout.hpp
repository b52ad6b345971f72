// Where a heatmap's colour bar goes in a viewport, computed once for the overlay that draws it,
// the SVG writer that writes it and the label layout that keeps labels off it: the bar at the
// right edge, ticks at round values (ticks.hpp) with their values at its right, its title above.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/camera.hpp"
#include "render/scene.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {

struct ColorbarTick {
  double value = 0.0;
  float y = 0.0f;    // pixels
  std::string text;  // its value, written as tick_label writes it
};

struct ColorbarLayout {
  float font = 0.0f;  // text size, pixels
  float x0 = 0.0f, x1 = 0.0f, top = 0.0f, bottom = 0.0f;  // the bar; the high value at the top
  // A tick's mark runs from x1 to x1 + 0.35 font; its text starts at x1 + 0.5 font, centred on y.
  std::vector<ColorbarTick> ticks;
  float title_x = 0.0f, title_bottom = 0.0f;  // the title centred at title_x, its bottom there
  Eigen::AlignedBox2f box;                    // bar, ticks, values and title
};

// The colour bar of the scene's heatmap, if it has one shown (no ticks for a range that cannot be
// drawn: drawable_range).
std::optional<ColorbarLayout> colorbar_layout(const Scene& scene, const Viewport& viewport,
                                              const TextMetrics& metrics = TextMetrics::overlay());

}  // namespace riemlab::render
