// The overlay's charts (Overlay::draw_chart): the chart's layout (chart_layout.hpp) painted into
// a Dear ImGui draw list, then its boxes and lines (chart_lines.cpp) clipped to the plot area.
#include "render/overlay.hpp"

#include <imgui.h>

#include <cmath>

#include "render/chart_layout.hpp"
#include "render/overlay_detail.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {

void Overlay::paint(ImDrawList& list, const ChartMark& m) const {
  const ImVec2 a(m.a.x(), m.a.y()), b(m.b.x(), m.b.y());
  switch (m.kind) {
    case ChartMark::Kind::segment: list.AddLine(a, b, detail::to_u32(m.colour), m.width); break;
    case ChartMark::Kind::rectangle: list.AddRectFilled(a, b, detail::to_u32(m.colour)); break;
    case ChartMark::Kind::ring: list.AddCircle(a, m.radius, detail::to_u32(m.colour), 12, m.width); break;
    case ChartMark::Kind::text: paint_text(list, m); break;
  }
}

// A text with its sub- and superscripts (render/text_metrics.hpp), as the canvas's labels set it.
void Overlay::paint_text(ImDrawList& list, const ChartMark& m) const {
  const TextLayout t = layout_text(m.text, m.size);
  const float x0 = std::round(m.a.x() - m.align_x * t.width), y0 = std::round(m.a.y() - m.align_y * m.size);
  for (const PlacedRun& run : t.runs) text(list, run.size, x0 + run.x, y0 + run.y, m.colour, run.text.c_str());
}

void Overlay::draw_chart(ImDrawList& list, const Chart& chart) const {
  const ChartLayout layout = layout_chart(chart);
  for (const ChartMark& m : layout.marks) paint(list, m);
  if (!layout.plot) return;
  const PlotArea& a = *layout.plot;
  list.PushClipRect(ImVec2(a.left, a.top), ImVec2(a.right, a.bottom), true);
  for (const ChartMark& m : layout.plot_marks) paint(list, m);
  detail::draw_chart_lines(list, chart, a);
  list.PopClipRect();
}

}  // namespace riemlab::render
