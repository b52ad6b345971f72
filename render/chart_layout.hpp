// A chart (scene.hpp's Chart) laid out in pixels, y down: its plot rectangle with the data ->
// pixel map, and the marks of its background, title, axes (grid, ticks at round values,
// ticks.hpp), boxes and matrix cells. The one layout of a chart: the overlay paints it with
// Dear ImGui (chart_overlay.cpp), the figures' canvas as world geometry (scenes/figures/
// canvas.hpp). A chart's lines are data: each painter maps them through the plot and clips them
// to it (clip_segment).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/scene.hpp"

namespace riemlab::render {

// The plot rectangle in pixels and the data ranges it shows.
struct PlotArea {
  float left = 0, right = 0, top = 0, bottom = 0;
  float xr0 = 0, xr1 = 1, yr0 = 0, yr1 = 1;
  float px(float x) const { return left + (x - xr0) / (xr1 - xr0) * (right - left); }
  float py(float y) const { return bottom - (y - yr0) / (yr1 - yr0) * (bottom - top); }
  // In double, for data far outside the ranges (then clipped).
  Eigen::Vector2d pixel(const Eigen::Vector2d& data) const;
};

// One mark, in pixels: a segment a-b, a filled rectangle with corners a and b, a ring of
// `radius` about a, or a text whose point (align_x, align_y) of its box (0: left or top) is at a.
struct ChartMark {
  enum class Kind { segment, rectangle, ring, text };
  // What a mark is drawn over, for a painter that orders by depth rather than by drawing order.
  enum class Stratum { background, grid, data, ink };
  Kind kind = Kind::segment;
  Stratum stratum = Stratum::ink;
  Eigen::Vector2f a = Eigen::Vector2f::Zero(), b = Eigen::Vector2f::Zero();
  Color colour = rgba(0, 0, 0);
  float width = 1.0f;  // of a segment or a ring's stroke
  float radius = 0.0f;
  std::string text;
  float size = 0.0f;  // a text's line height
  float align_x = 0.0f, align_y = 0.0f;
};

struct ChartLayout {
  // Without a plot (a matrix, no room for the axes, a range that cannot be drawn) there are no
  // plot marks and the lines are not drawn.
  std::optional<PlotArea> plot;
  std::vector<ChartMark> marks;       // in drawing order
  std::vector<ChartMark> plot_marks;  // the boxes, drawn after `marks`, clipped to the plot
};

// The chart in its rectangle (origin, size): the plot inside it, with room for the title, the
// tick values and the axis labels. Nothing for a chart whose rectangle or font is not drawable.
ChartLayout layout_chart(const Chart& chart);

// The chart's axes, boxes and lines on a given plot rectangle (in pixels; its data ranges are
// the chart's), or its matrix's cells tiling it (labels outside), for a figure that places its
// plot itself. The chart's origin, size, title and background are not used.
ChartLayout layout_chart(const Chart& chart, float left, float top, float right, float bottom);

// The part of segment a-b inside the rectangle [lo, hi] (Liang-Barsky), in double, so that data
// far outside a chart's axes never reach float geometry. False if none of it is inside.
bool clip_segment(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi);

// A mark of `plot_marks` cut to the plot: a segment clipped, a rectangle intersected, a ring
// kept if its centre is inside. Nothing if none of it is. For painters without a clip rectangle.
std::optional<ChartMark> clip_to_plot(const ChartMark& mark, const PlotArea& plot);

}  // namespace riemlab::render
