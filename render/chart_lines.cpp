// A chart's lines drawn into the overlay's draw list (overlay_detail.hpp): clipped to the plot
// area, thinned to what a pixel column can show, and cut into pieces Dear ImGui can take.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "render/overlay_detail.hpp"

namespace riemlab::render {
namespace {

using detail::to_u32;

// A run of a chart line that never moves leftward (a time series) covers, within one pixel
// column, the pixels between its lowest and highest point there: it is drawn through its first,
// lowest, highest and last points in each column, in their order, so that the cost of a line
// is bounded by the chart's width in pixels, however many points it has. Returns the run as it
// is if it turns back or has no column of more than two points.
std::vector<ImVec2> column_extremes(const std::vector<ImVec2>& run) {
  bool crowded = false;
  for (std::size_t i = 1; i < run.size(); ++i) {
    if (run[i].x < run[i - 1].x) return run;  // it turns back: kept as it is
    crowded = crowded || (i >= 2 && std::floor(run[i].x) == std::floor(run[i - 2].x));
  }
  if (!crowded) return run;
  std::vector<ImVec2> out;
  std::size_t first = 0;
  while (first < run.size()) {
    const float column = std::floor(run[first].x);
    std::size_t last = first, low = first, high = first;
    while (last + 1 < run.size() && std::floor(run[last + 1].x) == column) {
      ++last;
      if (run[last].y < run[low].y) low = last;
      if (run[last].y > run[high].y) high = last;
    }
    std::size_t keep[4] = {first, std::min(low, high), std::max(low, high), last};
    for (int k = 0; k < 4; ++k) {
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(run[keep[k]]);
    }
    first = last + 1;
  }
  return out;
}

// Points per AddPolyline call: Dear ImGui 1.86 puts 5 normals per point on the stack (alloca)
// and draws one call with 16-bit indices, so a long line is drawn in pieces sharing their ends.
constexpr std::size_t kPolylinePiece = 2048;

// A run of visible pixel points drawn: reduced to its extremes per pixel column
// (column_extremes), in pieces (kPolylinePiece).
void draw_run(ImDrawList& list, std::vector<ImVec2>& run, ImU32 colour, float width) {
  const std::vector<ImVec2> drawn = column_extremes(run);
  if (drawn.size() < run.size()) {
    // Reduced, it turns back and forth within columns: separate segments, as a polyline's
    // joins at such hairpins degenerate in Dear ImGui.
    for (std::size_t i = 0; i + 1 < drawn.size(); ++i) list.AddLine(drawn[i], drawn[i + 1], colour, width);
  } else {
    for (std::size_t first = 0; first + 1 < drawn.size(); first += kPolylinePiece - 1) {
      const std::size_t n = std::min(kPolylinePiece, drawn.size() - first);
      list.AddPolyline(drawn.data() + first, static_cast<int>(n), colour, 0, width);
    }
  }
  run.clear();
}

}  // namespace

namespace detail {

void draw_chart_lines(ImDrawList& list, const Chart& chart, const PlotArea& a) {
  constexpr double kMinStep = 0.02;
  const double margin = 4.0;
  const Eigen::Vector2d lo(a.left - margin, a.top - margin), hi(a.right + margin, a.bottom + margin);
  const auto pixel = [&](const Eigen::Vector2f& p) { return a.pixel(p.cast<double>()); };
  const auto near = [&](const ImVec2& p, const ImVec2& q) {
    return std::abs(p.x - q.x) < kMinStep && std::abs(p.y - q.y) < kMinStep;
  };
  long long budget = kMaxChartPoints;
  for (const ChartLine& line : chart.lines) {
    const ImU32 colour = to_u32(line.color);
    const float width = std::clamp(line.width, 0.0f, static_cast<float>(kMaxPixelSize));
    if (!(width > 0.0f)) continue;
    std::vector<ImVec2> run;
    const std::size_t n = static_cast<std::size_t>(
        std::min<long long>(static_cast<long long>(line.points.size()), budget));
    budget -= static_cast<long long>(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      Eigen::Vector2d pa = pixel(line.points[i]), pb = pixel(line.points[i + 1]);
      if (!pa.allFinite() || !pb.allFinite() || !clip_segment(pa, pb, lo, hi)) {
        draw_run(list, run, colour, width);
        continue;
      }
      const ImVec2 fa(static_cast<float>(pa.x()), static_cast<float>(pa.y()));
      const ImVec2 fb(static_cast<float>(pb.x()), static_cast<float>(pb.y()));
      if (run.empty() || !near(run.back(), fa)) {
        draw_run(list, run, colour, width);
        run.push_back(fa);
      }
      // The end of a segment is kept if it moved, or if it is the end of the line or of its run.
      if (!near(run.back(), fb) || i + 2 == n) run.push_back(fb);
    }
    draw_run(list, run, colour, width);
  }
}

}  // namespace detail
}  // namespace riemlab::render
