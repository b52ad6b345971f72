// Where a heatmap's colour bar goes in a viewport, computed once for the overlay that draws it,
// the SVG writer that writes it and the label layout that keeps labels off it: the bar at the
// right edge as strips of the colour map, ticks at round values (ticks.hpp) with their values at
// its right, its title above. The two writers only emit what this holds.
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

// One horizontal strip of the bar, from y0 down to y1 (pixels; y1 reaches 0.5 pixel into the next
// strip, so that no seam shows), coloured from the colour map at t_top to t_bottom (in [0, 1]).
struct ColorbarStrip {
  float y0 = 0.0f, y1 = 0.0f;
  float t_top = 0.0f, t_bottom = 0.0f;
};

// The strips of a bar: enough that the steps between them do not show.
inline constexpr int kColorbarStrips = 64;

struct ColorbarLayout {
  float font = 0.0f;  // text size, pixels
  float x0 = 0.0f, x1 = 0.0f, top = 0.0f, bottom = 0.0f;  // the bar; the high value at the top
  std::vector<ColorbarStrip> strips;                       // top to bottom
  Color ink;  // the outline, the tick marks and the text
  // A tick's mark runs from x1 to tick_end; its text starts at text_x, centred on y.
  float tick_end = 0.0f, text_x = 0.0f;
  std::vector<ColorbarTick> ticks;
  float title_x = 0.0f, title_bottom = 0.0f;  // the title centred at title_x, its bottom there
  Eigen::AlignedBox2f box;                    // bar, ticks, values and title
};

// The colour bar of the scene's heatmap, if it has one shown (no ticks for a range that cannot be
// drawn: drawable_range).
std::optional<ColorbarLayout> colorbar_layout(const Scene& scene, const Viewport& viewport,
                                              const TextMetrics& metrics = TextMetrics::overlay());

}  // namespace riemlab::render
