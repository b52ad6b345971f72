// What the overlay's sources share (overlay.cpp, chart_overlay.cpp, chart_lines.cpp): colours as
// Dear ImGui's packed RGBA and the drawing of a chart's lines. Internal to the overlay.
#pragma once

#include <imgui.h>

#include <Eigen/Core>

#include "render/chart_layout.hpp"
#include "render/scene.hpp"

namespace riemlab::render::detail {

inline ImU32 to_u32(const Color& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3])); }
inline ImU32 to_u32(const Eigen::Vector3f& c) { return to_u32(Color(c[0], c[1], c[2], 1.0f)); }

// The chart's lines (chart_lines.cpp): each segment clipped to the plot area in double, runs of
// visible points kept, points closer than 0.02 pixels to the last one kept dropped, each run
// drawn through its extremes per pixel column; at most kMaxChartPoints points over all lines.
void draw_chart_lines(ImDrawList& list, const Chart& chart, const PlotArea& area);

}  // namespace riemlab::render::detail
