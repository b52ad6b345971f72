// What the overlay's sources share (overlay.cpp, chart_overlay.cpp, chart_lines.cpp): colours as
// Dear ImGui's packed RGBA, a chart's plot rectangle with its data -> pixel map, and the drawing
// of a chart's lines. Internal to the overlay.
#pragma once

#include <imgui.h>

#include <Eigen/Core>

#include "render/scene.hpp"

namespace riemlab::render::detail {

inline ImU32 to_u32(const Color& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3])); }
inline ImU32 to_u32(const Eigen::Vector3f& c) { return to_u32(Color(c[0], c[1], c[2], 1.0f)); }

// The plot rectangle of a chart, inside its frame, and the data -> pixel map.
struct PlotArea {
  float left = 0, right = 0, top = 0, bottom = 0;
  float xr0 = 0, xr1 = 1, yr0 = 0, yr1 = 1;  // the data ranges
  float px(float x) const { return left + (x - xr0) / (xr1 - xr0) * (right - left); }
  float py(float y) const { return bottom - (y - yr0) / (yr1 - yr0) * (bottom - top); }
};

// The chart's lines (chart_lines.cpp): each segment clipped to the plot area in double, runs of
// visible points kept, points closer than 0.02 pixels to the last one kept dropped, each run
// drawn through its extremes per pixel column; at most kMaxChartPoints points over all lines.
void draw_chart_lines(ImDrawList& list, const Chart& chart, const PlotArea& area);

}  // namespace riemlab::render::detail
