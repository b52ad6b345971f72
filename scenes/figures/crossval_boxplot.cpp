// Fig. 7's boxplot on its canvas (crossval_boxplot.hpp): the text and legend, the axis, the box
// with its outliers and side labels, the strip of every split's error.
#include "scenes/figures/crossval_boxplot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scenes/figures/bimanual_common.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "render/ticks.hpp"

namespace riemlab::figures::detail {
namespace {

const render::Color kBoxBlue = render::rgba(0.1f, 0.25f, 0.8f);
constexpr float kChartText = 20.0f;

// Labels at the right of the box, pushed apart vertically so that none overlap, each on a white
// backing that hides the grid lines behind it.
struct SideLabel {
  double y;
  std::string text;
  render::Color colour;
};
void place_side_labels(Canvas& canvas, std::vector<SideLabel> labels, double x, double gap, float size) {
  std::sort(labels.begin(), labels.end(), [](const SideLabel& a, const SideLabel& b) { return a.y < b.y; });
  for (std::size_t i = 1; i < labels.size(); ++i)
    labels[i].y = std::max(labels[i].y, labels[i - 1].y + gap);
  for (const SideLabel& l : labels) {
    canvas.rectangle(x - 4, l.y - 0.55 * size, x + text_width(l.text, size) + 4, l.y + 0.55 * size, palette::white, 2);
    canvas.text(l.text, x, l.y, size, l.colour, 0.0, 0.5);
  }
}

// The 1.5-IQR outlier mark (MATLAB's, as the paper's: a red +).
void plus_marker(Canvas& canvas, double x, double y, const render::Color& colour) {
  canvas.line({{x - 8, y}, {x + 8, y}}, colour, 3.0f, 4);
  canvas.line({{x, y - 8}, {x, y + 8}}, colour, 3.0f, 4);
}

// Horizontal offsets for marks at heights `ys` (design pixels) so that no two of them are closer
// than `spacing` in both directions: each goes to the nearest free one of 0, +s, -s, +2s, ...
std::vector<double> dodge(const std::vector<double>& ys, double spacing) {
  std::vector<double> xs;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    for (int k = 0;; ++k) {
      const double x = (k % 2 == 1 ? 1.0 : -1.0) * spacing * ((k + 1) / 2);
      bool free = true;
      for (std::size_t j = 0; j < i; ++j)
        free = free && !(std::abs(xs[j] - x) < spacing && std::abs(ys[j] - ys[i]) < spacing);
      if (free) {
        xs.push_back(x);
        break;
      }
    }
  }
  return xs;
}

}  // namespace

double draw_boxplot_text(Canvas& canvas, const bimanual::CrossvalResult& result,
                         const OutlierCounts& c, const std::string& data_path) {
  const bimanual::BoxStatistics& box = result.box;
  const std::size_t n = result.demonstration_ids.size();
  const int training = result.design.training_size;
  render::Scene& scene = canvas.scene();
  const render::Color ink = palette::black;
  style::add_title(scene, "Fig. 7: cross-validation, " + std::to_string(result.splits.size()) +
                              " train/validation splits");
  style::add_heading(scene, "each split: a Gaussian on ℬ fitted to " + std::to_string(training) +
                                " demonstrations, tested on the other " + std::to_string(n - training));
  style::add_heading(scene, "error: the mean over the validation samples of ‖Log_{q̂}(q_R)‖, q̂ = E[P(q_R | x_R, q_L, x_L)]",
                     -1.0f, 1);
  std::vector<std::string> notes;
  if (c.far > 0)
    notes.push_back("far outliers: " + std::to_string(c.far) + ", at " + style::range(fixed(c.far_low, 2), fixed(c.far_high, 2)) +
                    " rad (" + style::range(fixed(c.far_low / box.median, 1), fixed(c.far_high / box.median, 1)) +
                    " × the median), " + (c.far_disjoint == c.far ? "all" : std::to_string(c.far_disjoint) + " of them") +
                    " with validation locations absent from training. The paper: median about 0.15 rad, far outliers " +
                    style::range("0.5", "0.8") + " rad, from such splits; here " + fixed(box.median) + " and " +
                    style::range(fixed(c.far_low, 2), fixed(c.far_high, 2)) + " rad");
  notes.push_back("data: " + std::filesystem::path(data_path).filename().string() + ", " + std::to_string(n) +
                  " demonstrations (" + std::to_string(result.design.demonstrations_per_location) + " per location)");
  const double notes_top = style::add_notes(scene, notes);
  const double ly1 = notes_top - 30, ly0 = ly1 - 34;
  plus_marker(canvas, 40, ly0, palette::red);
  canvas.text("outlier, beyond 1.5 IQR (" + std::to_string(c.near) + ")", 58, ly0, kChartText, ink);
  canvas.marker(470, ly0, palette::red, 20.0f, render::MarkerShape::ring, 3);
  plus_marker(canvas, 470, ly0, palette::red);
  canvas.text("far outlier, beyond 3 IQR (" + std::to_string(c.far) + ")", 492, ly0, kChartText, ink);
  canvas.marker(40, ly1, palette::gray, 8.0f);
  canvas.text("a split", 58, ly1, kChartText, ink);
  canvas.marker(470, ly1, palette::orange, 12.0f, render::MarkerShape::diamond, 3);
  canvas.text("validation locations absent from training (" + std::to_string(c.disjoint) + ")", 492, ly1,
              kChartText, ink);
  return ly0;
}

BoxplotAxes boxplot_axes(const bimanual::BoxStatistics& box, double legend_top) {
  BoxplotAxes a;
  const render::Ticks ticks = render::round_ticks(box.minimum, box.maximum, 7);
  a.step = ticks.step > 0.0 ? ticks.step : 0.1;
  a.lo = std::floor((box.minimum - 0.3 * a.step) / a.step) * a.step;
  a.hi = std::ceil((box.maximum + 0.3 * a.step) / a.step) * a.step;
  a.T = style::kTitleBottom + 2 * style::kHeadingPitch + 70;
  a.B = legend_top - 70;
  a.box_x = a.L + 0.32 * (a.R - a.L);
  a.strip_x = a.L + 0.75 * (a.R - a.L);
  return a;
}

void draw_boxplot_axes(Canvas& canvas, const BoxplotAxes& a) {
  // The two columns as categories at x = 1 (the box, at box_x) and x = 2 (the strip, at strip_x).
  const double per_category = a.strip_x - a.box_x, x0 = 1.0 - (a.box_x - a.L) / per_category;
  render::Chart chart;
  chart.x_range = {static_cast<float>(x0), static_cast<float>(x0 + (a.R - a.L) / per_category)};
  chart.y_range = {static_cast<float>(a.lo), static_cast<float>(a.hi)};
  chart.y_ticks = static_cast<int>(std::lround((a.hi - a.lo) / a.step)) + 1;  // every multiple of step
  chart.x_tick_labels = {"boxplot", "every split"};
  chart.y_label = "rotation error (rad)";
  chart.axis_color = palette::black;
  chart.font_size = kChartText;
  canvas.chart(chart, a.L, a.T, a.R, a.B, {.background = 0, .grid = 1, .data = 2, .ink = 2});
}

json::Value draw_box(Canvas& canvas, const BoxplotAxes& a, const bimanual::BoxStatistics& box,
                     const OutlierCounts& c) {
  const render::Color ink = palette::black;
  const double x0 = a.box_x - a.half, x1 = a.box_x + a.half;
  canvas.rectangle(x0, a.py(box.upper_quartile), x1, a.py(box.lower_quartile), kBoxFill);
  canvas.line({{x0, a.py(box.upper_quartile)}, {x1, a.py(box.upper_quartile)}, {x1, a.py(box.lower_quartile)},
               {x0, a.py(box.lower_quartile)}}, kBoxBlue, 3.0f, 2, false, true);
  canvas.line({{x0, a.py(box.median)}, {x1, a.py(box.median)}}, palette::red, 5.0f, 3);
  for (const auto& [from, to] : {std::pair{box.upper_quartile, box.upper_whisker},
                                 std::pair{box.lower_quartile, box.lower_whisker}}) {
    canvas.line({{a.box_x, a.py(from)}, {a.box_x, a.py(to)}}, ink, 2.0f, 1, true);
    canvas.line({{a.box_x - 0.4 * a.half, a.py(to)}, {a.box_x + 0.4 * a.half, a.py(to)}}, ink, 2.5f, 2);
  }
  std::vector<double> outlier_y;
  for (const auto& o : box.outliers) outlier_y.push_back(a.py(o.value));
  const std::vector<double> dx = dodge(outlier_y, 18.0);
  json::Value outlier_marks;
  for (std::size_t k = 0; k < box.outliers.size(); ++k) {
    const double x = a.box_x + dx[k], y = outlier_y[k];
    plus_marker(canvas, x, y, palette::red);
    if (box.outliers[k].far) canvas.marker(x, y, palette::red, 20.0f, render::MarkerShape::ring, 3);
    outlier_marks.push_back(json::Value::Array{x, y});
  }
  if (c.far > 0) {
    const double bx = a.box_x + 24, top = a.py(c.far_high) - 6, bottom = a.py(c.far_low) + 6;
    canvas.line({{bx, top}, {bx + 8, top}, {bx + 8, bottom}, {bx, bottom}}, palette::red, 2.0f, 2);
    canvas.text("far outliers", bx + 18, 0.5 * (top + bottom), kChartText, palette::red, 0.0, 0.5);
  }
  place_side_labels(canvas,
                    {{a.py(box.median), "median " + fixed(box.median), palette::red},
                     {a.py(box.upper_quartile), "Q3 " + fixed(box.upper_quartile), kBoxBlue},
                     {a.py(box.lower_quartile), "Q1 " + fixed(box.lower_quartile), kBoxBlue},
                     {a.py(box.upper_whisker), "whisker " + fixed(box.upper_whisker), ink},
                     {a.py(box.lower_whisker), "whisker " + fixed(box.lower_whisker), ink}},
                    x1 + 14, 24, kChartText);
  return outlier_marks;
}

void draw_strip(Canvas& canvas, const BoxplotAxes& a, const bimanual::CrossvalResult& result) {
  const std::vector<double> errors = result.errors();
  std::vector<bool> is_far(result.splits.size(), false);
  for (const auto& o : result.box.outliers) is_far[o.index] = o.far;
  for (std::size_t i = 0; i < result.splits.size(); ++i) {
    const double u = std::fmod(0.5 + 0.6180339887 * static_cast<double>(i), 1.0);
    const bool d = result.splits[i].disjoint_locations;
    const double x = a.strip_x + 110 * (2 * u - 1), y = a.py(errors[i]);
    canvas.marker(x, y, d ? palette::orange : palette::gray, d ? 12.0f : 8.0f,
                  d ? render::MarkerShape::diamond : render::MarkerShape::disc, d ? 3 : 2);
    if (is_far[i]) canvas.marker(x, y, palette::red, 20.0f, render::MarkerShape::ring, 3);
  }
}

}  // namespace riemlab::figures::detail
