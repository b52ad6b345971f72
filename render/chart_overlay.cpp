// The overlay's charts (Overlay::draw_chart): a chart's frame and title, then either a matrix of
// coloured cells or axes with ticks, a grid and labels, its boxes and its lines (chart_lines.cpp)
// clipped to the plot area.
#include "render/overlay.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/overlay_detail.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {
namespace {

using detail::PlotArea;
using detail::to_u32;

std::string format_value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

// A boxplot's boxes. Boxes are axis-aligned: their coordinates are clamped to just outside the
// plot area, which the clip rectangle hides, so that values far outside the ranges stay finite.
void draw_boxes(ImDrawList& list, const Chart& chart, const PlotArea& a) {
  const auto cx = [&](float x) { return std::clamp(a.px(x), a.left - 10.0f, a.right + 10.0f); };
  const auto cy = [&](float y) { return std::clamp(a.py(y), a.top - 10.0f, a.bottom + 10.0f); };
  const std::size_t boxes = std::min(chart.boxes.size(), static_cast<std::size_t>(kMaxChartBoxes));
  for (std::size_t b = 0; b < boxes; ++b) {
    const ChartBox& box = chart.boxes[b];
    const float x0 = cx(box.x - box.half_width), x1 = cx(box.x + box.half_width), xm = cx(box.x);
    const ImU32 stroke = to_u32(box.stroke);
    list.AddLine(ImVec2(xm, cy(box.whisker_low)), ImVec2(xm, cy(box.q1)), stroke, 1.2f);
    list.AddLine(ImVec2(xm, cy(box.q3)), ImVec2(xm, cy(box.whisker_high)), stroke, 1.2f);
    const float cap = 0.25f * (x1 - x0);
    list.AddLine(ImVec2(xm - cap, cy(box.whisker_low)), ImVec2(xm + cap, cy(box.whisker_low)), stroke, 1.2f);
    list.AddLine(ImVec2(xm - cap, cy(box.whisker_high)), ImVec2(xm + cap, cy(box.whisker_high)), stroke, 1.2f);
    list.AddRectFilled(ImVec2(x0, cy(box.q3)), ImVec2(x1, cy(box.q1)), to_u32(box.fill));
    list.AddRect(ImVec2(x0, cy(box.q3)), ImVec2(x1, cy(box.q1)), stroke, 0.0f, 0, 1.2f);
    list.AddLine(ImVec2(x0, cy(box.median)), ImVec2(x1, cy(box.median)), stroke, 2.5f);
    const std::size_t outliers = std::min(box.outliers.size(), static_cast<std::size_t>(kMaxChartOutliers));
    for (std::size_t k = 0; k < outliers; ++k) {
      const float y = a.py(box.outliers[k]);
      if (!(y >= a.top - 4.0f && y <= a.bottom + 4.0f) || !(xm >= a.left - 4.0f && xm <= a.right + 4.0f)) continue;
      list.AddCircle(ImVec2(xm, y), 3.0f, stroke, 12, 1.0f);
    }
  }
}

}  // namespace

void Overlay::draw_chart(ImDrawList& list, const Chart& chart) const {
  const float fs = std::min(chart.font_size, static_cast<float>(kMaxFontSize));
  if (!(fs > 0.0f) || !chart.origin.allFinite() || !chart.size.allFinite() ||
      !(chart.origin.cwiseAbs().maxCoeff() <= kMaxPixelCoordinate) ||
      !(chart.size.cwiseAbs().maxCoeff() <= kMaxPixelCoordinate)) {
    return;
  }
  const ImVec2 c0(chart.origin.x(), chart.origin.y());
  const ImVec2 c1(chart.origin.x() + chart.size.x(), chart.origin.y() + chart.size.y());
  if (chart.background.w() > 0.0f) list.AddRectFilled(c0, c1, to_u32(chart.background));
  if (!chart.title.empty()) {
    text(list, fs * 1.1f, 0.5f * (c0.x + c1.x), c0.y + 4.0f, chart.axis_color, chart.title.c_str(),
         0.5f, 0.0f);
  }
  if (chart.matrix) {
    draw_matrix(list, chart, *chart.matrix);
    return;
  }
  PlotArea area;
  if (!chart_axes(list, chart, fs, area)) return;
  list.PushClipRect(ImVec2(area.left, area.top), ImVec2(area.right, area.bottom), true);
  draw_boxes(list, chart, area);
  detail::draw_chart_lines(list, chart, area);
  list.PopClipRect();
}

// The axes, ticks, grid and axis labels; false if there is no plot area or no drawable range
// (then only what could be drawn is).
bool Overlay::chart_axes(ImDrawList& list, const Chart& chart, float fs, PlotArea& a) const {
  const bool ranged = drawable_range(chart.x_range.x(), chart.x_range.y()) &&
                      drawable_range(chart.y_range.x(), chart.y_range.y());
  a.xr0 = chart.x_range.x(), a.xr1 = chart.x_range.y();
  a.yr0 = chart.y_range.x(), a.yr1 = chart.y_range.y();
  const float xr0 = a.xr0, xr1 = a.xr1, yr0 = a.yr0, yr1 = a.yr1;
  // The tick labels, so that the plot area leaves room for them inside the chart's rectangle.
  const int y_ticks = ranged ? std::min(chart.y_ticks, kMaxChartTicks) : 0;
  const int x_ticks = ranged ? std::min(chart.x_ticks, kMaxChartTicks) : 0;
  const std::size_t categories =
      ranged ? std::min(chart.x_tick_labels.size(), static_cast<std::size_t>(kMaxChartCategories)) : 0;
  std::vector<std::string> y_labels, x_labels;
  float widest_y = 0.0f;
  for (int i = 0; i < y_ticks && y_ticks > 1; ++i) {
    y_labels.push_back(format_value(yr0 + (yr1 - yr0) * i / (y_ticks - 1)));
    widest_y = std::max(widest_y, text_width(fs, y_labels.back().c_str()));
  }
  if (categories == 0) {
    for (int i = 0; i < x_ticks && x_ticks > 1; ++i) {
      x_labels.push_back(format_value(xr0 + (xr1 - xr0) * i / (x_ticks - 1)));
    }
  }
  const float last_x_half = x_labels.empty() ? 0.0f : 0.5f * text_width(fs, x_labels.back().c_str());
  const float c0x = chart.origin.x(), c0y = chart.origin.y();
  const float c1x = c0x + chart.size.x(), c1y = c0y + chart.size.y();
  a.left = c0x + std::max(fs * 4.0f, widest_y + 12.0f);
  a.right = c1x - std::max(fs * 1.0f, last_x_half + 2.0f);
  a.top = c0y + fs * (chart.title.empty() ? 1.0f : 2.4f), a.bottom = c1y - fs * 3.2f;
  const float left = a.left, right = a.right, top = a.top, bottom = a.bottom;
  if (right <= left || bottom <= top) return false;
  const ImU32 ink = to_u32(chart.axis_color);
  const ImU32 grid = to_u32(rgba(0.85f, 0.85f, 0.85f));
  for (std::size_t i = 0; i < y_labels.size(); ++i) {
    const float y = a.py(yr0 + (yr1 - yr0) * static_cast<float>(i) / (y_ticks - 1));
    list.AddLine(ImVec2(left, y), ImVec2(right, y), grid, 1.0f);
    list.AddLine(ImVec2(left - 5.0f, y), ImVec2(left, y), ink, 1.0f);
    text(list, fs, left - 8.0f, y, chart.axis_color, y_labels[i].c_str(), 1.0f, 0.5f);
  }
  for (std::size_t i = 0; i < categories; ++i) {
    const float x = a.px(static_cast<float>(i + 1));
    if (!(x >= left - 1.0f && x <= right + 1.0f)) continue;  // outside the x range
    list.AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 5.0f), ink, 1.0f);
    text(list, fs, x, bottom + 8.0f, chart.axis_color, chart.x_tick_labels[i].c_str(), 0.5f, 0.0f);
  }
  for (std::size_t i = 0; i < x_labels.size(); ++i) {
    const float x = a.px(xr0 + (xr1 - xr0) * static_cast<float>(i) / (x_ticks - 1));
    list.AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 5.0f), ink, 1.0f);
    text(list, fs, x, bottom + 8.0f, chart.axis_color, x_labels[i].c_str(), 0.5f, 0.0f);
  }
  list.AddLine(ImVec2(left, bottom), ImVec2(right, bottom), ink, 1.5f);
  list.AddLine(ImVec2(left, top), ImVec2(left, bottom), ink, 1.5f);
  if (!chart.x_label.empty()) {
    text(list, fs, 0.5f * (left + right), bottom + fs * 1.8f, chart.axis_color,
         chart.x_label.c_str(), 0.5f, 0.0f);
  }
  if (!chart.y_label.empty()) {
    text(list, fs, left, top - 4.0f, chart.axis_color, chart.y_label.c_str(), 0.5f, 1.0f);
  }
  return ranged;
}

void Overlay::draw_matrix(ImDrawList& list, const Chart& chart, const ChartMatrix& m) const {
  if (m.rows <= 0 || m.cols <= 0 || m.rows > kMaxMatrixSide || m.cols > kMaxMatrixSide ||
      m.values.size() != static_cast<std::size_t>(m.rows) * m.cols || !drawable_range(m.low, m.high)) {
    return;
  }
  const float fs = std::min(chart.font_size, static_cast<float>(kMaxFontSize));
  const float label_w = m.row_labels.empty() ? 4.0f : fs * 3.0f;
  const float label_h = m.col_labels.empty() ? 4.0f : fs * 1.6f;
  const float left = chart.origin.x() + label_w;
  const float top = chart.origin.y() + (chart.title.empty() ? 4.0f : fs * 2.0f) + label_h;
  const float right = chart.origin.x() + chart.size.x() - 4.0f;
  const float bottom = chart.origin.y() + chart.size.y() - 4.0f;
  const float cw = (right - left) / m.cols, ch = (bottom - top) / m.rows;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const float v = m.values[static_cast<std::size_t>(r) * m.cols + c];
      const float t = (v - m.low) / (m.high - m.low);
      const ImVec2 a(left + c * cw, top + r * ch), b(left + (c + 1) * cw, top + (r + 1) * ch);
      list.AddRectFilled(a, b, to_u32(colormap(m.colormap, t)));
      if (m.show_values) {
        text(list, std::min(fs, 0.45f * ch), 0.5f * (a.x + b.x), 0.5f * (a.y + b.y),
             rgba(0.0f, 0.0f, 0.0f), format_value(v).c_str(), 0.5f, 0.5f);
      }
    }
  }
  list.AddRect(ImVec2(left, top), ImVec2(right, bottom), to_u32(chart.axis_color), 0.0f, 0, 1.0f);
  for (std::size_t r = 0; r < m.row_labels.size() && r < static_cast<std::size_t>(m.rows); ++r) {
    text(list, fs, left - 4.0f, top + (r + 0.5f) * ch, chart.axis_color, m.row_labels[r].c_str(),
         1.0f, 0.5f);
  }
  for (std::size_t c = 0; c < m.col_labels.size() && c < static_cast<std::size_t>(m.cols); ++c) {
    text(list, fs, left + (c + 0.5f) * cw, top - 4.0f, chart.axis_color, m.col_labels[c].c_str(),
         0.5f, 1.0f);
  }
}

}  // namespace riemlab::render
