// A chart's layout (chart_layout.hpp): the plot inside the chart's rectangle, the axes with
// round ticks, the boxes, the matrix cells. Sizes scale with the chart's font (16 pixels: ticks 5
// pixels long, axes 1.5 wide).
#include "render/chart_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "render/colormap.hpp"
#include "render/text_metrics.hpp"
#include "render/ticks.hpp"

namespace riemlab::render {
namespace {

using Kind = ChartMark::Kind;
using Stratum = ChartMark::Stratum;

const Color kGrid = rgba(0.85f, 0.85f, 0.85f);

float font_of(const Chart& chart) { return std::min(chart.font_size, static_cast<float>(kMaxFontSize)); }

// The marks a layout is made of.
ChartMark segment(float x0, float y0, float x1, float y1, const Color& c, float width, Stratum s) {
  ChartMark m;
  m.kind = Kind::segment, m.stratum = s, m.a = {x0, y0}, m.b = {x1, y1}, m.colour = c, m.width = width;
  return m;
}
ChartMark rectangle(float x0, float y0, float x1, float y1, const Color& c, Stratum s) {
  ChartMark m = segment(x0, y0, x1, y1, c, 0.0f, s);
  m.kind = Kind::rectangle;
  return m;
}
ChartMark text(std::string s, float size, float x, float y, const Color& c, float ax, float ay) {
  ChartMark m;
  m.kind = Kind::text, m.a = {x, y}, m.colour = c, m.text = std::move(s), m.size = size;
  m.align_x = ax, m.align_y = ay;
  return m;
}

// A text's width as both painters set it: with its sub- and superscripts (text_metrics.hpp).
float width_of(const std::string& s, float size) { return layout_text(s, size).width; }

// The ticks of one axis: at round values (ticks.hpp), at most `most` of them, or none.
Ticks axis_ticks(float low, float high, int most) {
  if (most < 2) return {};
  return round_ticks(low, high, std::min(most, kMaxChartTicks));
}

std::size_t category_count(const Chart& chart) {
  return std::min(chart.x_tick_labels.size(), static_cast<std::size_t>(kMaxChartCategories));
}

bool ranged(const Chart& chart) {
  return drawable_range(chart.x_range.x(), chart.x_range.y()) &&
         drawable_range(chart.y_range.x(), chart.y_range.y());
}

// The grid, ticks, values, axis lines and axis labels on the plot `a`.
// Without drawable ranges, only the axis lines and labels.
void add_axes(ChartLayout& out, const Chart& chart, const PlotArea& a) {
  const float fs = font_of(chart), u = fs / 16.0f;
  const Color& ink = chart.axis_color;
  const bool ticked = ranged(chart);
  const Ticks yt = ticked ? axis_ticks(a.yr0, a.yr1, chart.y_ticks) : Ticks{};
  for (double v : yt.values) {
    const float y = a.py(static_cast<float>(v));
    out.marks.push_back(segment(a.left, y, a.right, y, kGrid, u, Stratum::grid));
    out.marks.push_back(segment(a.left - 5 * u, y, a.left, y, ink, u, Stratum::ink));
    out.marks.push_back(text(tick_label(v, yt.decimals), fs, a.left - 8 * u, y, ink, 1.0f, 0.5f));
  }
  const std::size_t categories = ticked ? category_count(chart) : 0;
  std::vector<std::pair<float, std::string>> xs;  // tick positions in data and their texts
  for (std::size_t i = 0; i < categories; ++i) xs.emplace_back(static_cast<float>(i + 1), chart.x_tick_labels[i]);
  if (ticked && categories == 0) {
    const Ticks xt = axis_ticks(a.xr0, a.xr1, chart.x_ticks);
    for (double v : xt.values) xs.emplace_back(static_cast<float>(v), tick_label(v, xt.decimals));
  }
  for (const auto& [value, label] : xs) {
    const float x = a.px(value);
    if (!(x >= a.left - 1.0f && x <= a.right + 1.0f)) continue;  // a category outside the range
    if (chart.x_grid) out.marks.push_back(segment(x, a.top, x, a.bottom, kGrid, u, Stratum::grid));
    if (!chart.x_axis_ticks) continue;
    out.marks.push_back(segment(x, a.bottom, x, a.bottom + 5 * u, ink, u, Stratum::ink));
    out.marks.push_back(text(label, fs, x, a.bottom + 8 * u, ink, 0.5f, 0.0f));
  }
  out.marks.push_back(segment(a.left, a.bottom, a.right, a.bottom, ink, 1.5f * u, Stratum::ink));
  out.marks.push_back(segment(a.left, a.top, a.left, a.bottom, ink, 1.5f * u, Stratum::ink));
  if (!chart.x_label.empty())
    out.marks.push_back(text(chart.x_label, fs, 0.5f * (a.left + a.right), a.bottom + fs * 1.8f, ink, 0.5f, 0.0f));
  // The y label above the axis, clear of the top tick's value.
  if (!chart.y_label.empty())
    out.marks.push_back(text(chart.y_label, fs, a.left, a.top - 0.5f * fs - 3 * u, ink, 0.5f, 1.0f));
}

// A boxplot's boxes. Their coordinates are clamped to just outside the plot area, which a
// painter clips, so that values far outside the ranges stay finite.
void add_boxes(ChartLayout& out, const Chart& chart, const PlotArea& a) {
  const auto cx = [&](float x) { return std::clamp(a.px(x), a.left - 10.0f, a.right + 10.0f); };
  const auto cy = [&](float y) { return std::clamp(a.py(y), a.top - 10.0f, a.bottom + 10.0f); };
  std::vector<ChartMark>& m = out.plot_marks;
  const std::size_t boxes = std::min(chart.boxes.size(), static_cast<std::size_t>(kMaxChartBoxes));
  for (std::size_t i = 0; i < boxes; ++i) {
    const ChartBox& box = chart.boxes[i];
    const float x0 = cx(box.x - box.half_width), x1 = cx(box.x + box.half_width), xm = cx(box.x);
    const float low = cy(box.whisker_low), high = cy(box.whisker_high), q1 = cy(box.q1), q3 = cy(box.q3);
    const Color& stroke = box.stroke;
    const float cap = 0.25f * (x1 - x0);
    m.push_back(segment(xm, low, xm, q1, stroke, 1.2f, Stratum::data));
    m.push_back(segment(xm, q3, xm, high, stroke, 1.2f, Stratum::data));
    m.push_back(segment(xm - cap, low, xm + cap, low, stroke, 1.2f, Stratum::data));
    m.push_back(segment(xm - cap, high, xm + cap, high, stroke, 1.2f, Stratum::data));
    m.push_back(rectangle(x0, q3, x1, q1, box.fill, Stratum::data));
    for (const auto& [p, q] : {std::pair{Eigen::Vector2f(x0, q3), Eigen::Vector2f(x1, q3)},
                               std::pair{Eigen::Vector2f(x1, q3), Eigen::Vector2f(x1, q1)},
                               std::pair{Eigen::Vector2f(x1, q1), Eigen::Vector2f(x0, q1)},
                               std::pair{Eigen::Vector2f(x0, q1), Eigen::Vector2f(x0, q3)}})
      m.push_back(segment(p.x(), p.y(), q.x(), q.y(), stroke, 1.2f, Stratum::ink));
    m.push_back(segment(x0, cy(box.median), x1, cy(box.median), stroke, 2.5f, Stratum::ink));
    const std::size_t outliers = std::min(box.outliers.size(), static_cast<std::size_t>(kMaxChartOutliers));
    for (std::size_t k = 0; k < outliers; ++k) {
      const float y = a.py(box.outliers[k]);
      if (!(y >= a.top - 4.0f && y <= a.bottom + 4.0f) || !(xm >= a.left - 4.0f && xm <= a.right + 4.0f)) continue;
      ChartMark ring = segment(xm, y, xm, y, stroke, 1.0f, Stratum::ink);
      ring.kind = Kind::ring, ring.radius = 3.0f;
      m.push_back(ring);
    }
  }
}

std::string value_text(const ChartMatrix& m, double v) {
  if (m.value_decimals >= 0) return tick_label(v, std::min(m.value_decimals, kMaxValueDecimals));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

// White text on a dark cell, black on a light one (luma, Rec. 709 weights, below 0.55).
Color ink_on(const Eigen::Vector3f& cell) {
  const float luma = 0.2126f * cell[0] + 0.7152f * cell[1] + 0.0722f * cell[2];
  return luma < 0.55f ? rgba(1.0f, 1.0f, 1.0f) : rgba(0.0f, 0.0f, 0.0f);
}

bool drawable_matrix(const ChartMatrix& m) {
  return m.rows > 0 && m.cols > 0 && m.rows <= kMaxMatrixSide && m.cols <= kMaxMatrixSide &&
         m.values.size() == static_cast<std::size_t>(m.rows) * m.cols && drawable_range(m.low, m.high);
}

// The matrix's cells tiling [left, right] x [top, bottom] (row 0 at the top), their values if
// asked, the frame, the row labels at its left and the column labels above it.
void add_matrix(ChartLayout& out, const Chart& chart, float left, float top, float right, float bottom) {
  const ChartMatrix& m = *chart.matrix;
  const float fs = font_of(chart);
  const float cw = (right - left) / m.cols, ch = (bottom - top) / m.rows;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const float v = m.values[static_cast<std::size_t>(r) * m.cols + c];
      const Eigen::Vector3f rgb = colormap(m.colormap, (v - m.low) / (m.high - m.low));
      const float x0 = left + c * cw, y0 = top + r * ch, x1 = x0 + cw, y1 = y0 + ch;
      out.marks.push_back(rectangle(x0, y0, x1, y1, rgba(rgb[0], rgb[1], rgb[2]), Stratum::grid));
      if (m.show_values)
        out.marks.push_back(text(value_text(m, v), std::min(fs, 0.45f * ch), 0.5f * (x0 + x1), 0.5f * (y0 + y1),
                                 ink_on(rgb), 0.5f, 0.5f));
    }
  }
  const Color& ink = chart.axis_color;
  for (const auto& [p, q] : {std::pair{Eigen::Vector2f(left, top), Eigen::Vector2f(right, top)},
                             std::pair{Eigen::Vector2f(right, top), Eigen::Vector2f(right, bottom)},
                             std::pair{Eigen::Vector2f(right, bottom), Eigen::Vector2f(left, bottom)},
                             std::pair{Eigen::Vector2f(left, bottom), Eigen::Vector2f(left, top)}})
    out.marks.push_back(segment(p.x(), p.y(), q.x(), q.y(), ink, 1.0f, Stratum::ink));
  for (std::size_t r = 0; r < m.row_labels.size() && r < static_cast<std::size_t>(m.rows); ++r)
    out.marks.push_back(text(m.row_labels[r], fs, left - 4.0f, top + (r + 0.5f) * ch, ink, 1.0f, 0.5f));
  for (std::size_t c = 0; c < m.col_labels.size() && c < static_cast<std::size_t>(m.cols); ++c)
    out.marks.push_back(text(m.col_labels[c], fs, left + (c + 0.5f) * cw, top - 4.0f, ink, 0.5f, 1.0f));
}

// The matrix inside the chart's rectangle, with room for its labels and the title.
void add_inner_matrix(ChartLayout& out, const Chart& chart) {
  const ChartMatrix& m = *chart.matrix;
  const float fs = font_of(chart);
  const float label_w = m.row_labels.empty() ? 4.0f : fs * 3.0f;
  const float label_h = m.col_labels.empty() ? 4.0f : fs * 1.6f;
  add_matrix(out, chart, chart.origin.x() + label_w,
             chart.origin.y() + (chart.title.empty() ? 4.0f : fs * 2.0f) + label_h,
             chart.origin.x() + chart.size.x() - 4.0f, chart.origin.y() + chart.size.y() - 4.0f);
}

// The plot inside the chart's rectangle: room at the left for the widest y value, at the right
// for half the last x value, above for the title, below for the x values and label.
PlotArea inner_plot(const Chart& chart) {
  const float fs = font_of(chart), u = fs / 16.0f;
  PlotArea a;
  a.xr0 = chart.x_range.x(), a.xr1 = chart.x_range.y(), a.yr0 = chart.y_range.x(), a.yr1 = chart.y_range.y();
  float widest_y = 0.0f, last_x_half = 0.0f;
  if (ranged(chart)) {
    const Ticks yt = axis_ticks(a.yr0, a.yr1, chart.y_ticks);
    for (double v : yt.values) widest_y = std::max(widest_y, width_of(tick_label(v, yt.decimals), fs));
    const Ticks xt = axis_ticks(a.xr0, a.xr1, chart.x_ticks);
    if (category_count(chart) == 0 && chart.x_axis_ticks && !xt.values.empty())
      last_x_half = 0.5f * width_of(tick_label(xt.values.back(), xt.decimals), fs);
  }
  const float c0x = chart.origin.x(), c0y = chart.origin.y();
  a.left = c0x + std::max(fs * 4.0f, widest_y + 12.0f * u);
  a.right = c0x + chart.size.x() - std::max(fs * 1.0f, last_x_half + 2.0f * u);
  // Room above the plot for the title and for the y label (add_axes), or for half the top tick's value.
  a.top = c0y + (chart.title.empty() ? 0.0f : 1.4f * fs) +
          (chart.y_label.empty() ? fs : 1.5f * fs + 4.0f * u);
  a.bottom = c0y + chart.size.y() - fs * 3.2f;
  return a;
}

bool drawable_frame(const Chart& chart) {
  return font_of(chart) > 0.0f && chart.origin.allFinite() && chart.size.allFinite() &&
         chart.origin.cwiseAbs().maxCoeff() <= kMaxPixelCoordinate &&
         chart.size.cwiseAbs().maxCoeff() <= kMaxPixelCoordinate;
}

// The axes and boxes on `a`, if it has room and the ranges can be drawn.
void add_plot(ChartLayout& out, const Chart& chart, const PlotArea& a) {
  if (!(a.right > a.left) || !(a.bottom > a.top) || !drawable_frame(chart)) return;
  add_axes(out, chart, a);
  if (!ranged(chart)) return;
  out.plot = a;
  add_boxes(out, chart, a);
}

}  // namespace

Eigen::Vector2d PlotArea::pixel(const Eigen::Vector2d& p) const {
  const double sx = (static_cast<double>(right) - left) / (static_cast<double>(xr1) - xr0);
  const double sy = (static_cast<double>(bottom) - top) / (static_cast<double>(yr1) - yr0);
  return {left + (p.x() - xr0) * sx, bottom - (p.y() - yr0) * sy};
}

ChartLayout layout_chart(const Chart& chart) {
  ChartLayout out;
  if (!drawable_frame(chart)) return out;
  const float fs = font_of(chart);
  const Eigen::Vector2f c0 = chart.origin, c1 = chart.origin + chart.size;
  if (chart.background.w() > 0.0f)
    out.marks.push_back(rectangle(c0.x(), c0.y(), c1.x(), c1.y(), chart.background, Stratum::background));
  if (!chart.title.empty())
    out.marks.push_back(text(chart.title, fs * 1.1f, 0.5f * (c0.x() + c1.x()), c0.y() + 4.0f, chart.axis_color, 0.5f, 0.0f));
  if (chart.matrix) {
    if (drawable_matrix(*chart.matrix)) add_inner_matrix(out, chart);
    return out;
  }
  add_plot(out, chart, inner_plot(chart));
  return out;
}

ChartLayout layout_chart(const Chart& chart, float left, float top, float right, float bottom) {
  ChartLayout out;
  if (chart.matrix) {
    if (drawable_frame(chart) && drawable_matrix(*chart.matrix) && right > left && bottom > top)
      add_matrix(out, chart, left, top, right, bottom);
    return out;
  }
  PlotArea a;
  a.left = left, a.top = top, a.right = right, a.bottom = bottom;
  a.xr0 = chart.x_range.x(), a.xr1 = chart.x_range.y(), a.yr0 = chart.y_range.x(), a.yr1 = chart.y_range.y();
  add_plot(out, chart, a);
  return out;
}

bool clip_segment(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double p[2] = {-d[axis], d[axis]};
    const double q[2] = {a[axis] - lo[axis], hi[axis] - a[axis]};
    for (int k = 0; k < 2; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return false;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  if (!(t0 <= t1)) return false;
  const Eigen::Vector2d start = a + t0 * d, end = a + t1 * d;
  a = start;
  b = end;
  return true;
}

std::optional<ChartMark> clip_to_plot(const ChartMark& mark, const PlotArea& plot) {
  const Eigen::Vector2d lo(plot.left, plot.top), hi(plot.right, plot.bottom);
  ChartMark out = mark;
  if (mark.kind == Kind::segment) {
    Eigen::Vector2d a = mark.a.cast<double>(), b = mark.b.cast<double>();
    if (!clip_segment(a, b, lo, hi)) return std::nullopt;
    out.a = a.cast<float>(), out.b = b.cast<float>();
  } else if (mark.kind == Kind::rectangle) {
    const Eigen::Vector2f a = mark.a.cwiseMin(mark.b).cwiseMax(lo.cast<float>());
    const Eigen::Vector2f b = mark.a.cwiseMax(mark.b).cwiseMin(hi.cast<float>());
    if (!(a.x() < b.x() && a.y() < b.y())) return std::nullopt;
    out.a = a, out.b = b;
  } else if (!((mark.a.array() >= lo.cast<float>().array()).all() &&
               (mark.a.array() <= hi.cast<float>().array()).all())) {
    return std::nullopt;
  }
  return out;
}

}  // namespace riemlab::render
