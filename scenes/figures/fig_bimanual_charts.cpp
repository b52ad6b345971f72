// The bimanual charts of Sec. IV, drawn on a flat canvas (fig_bimanual.hpp):
//   Fig. 7   the boxplot of the cross-validation errors over the C(12, 8) = 495 splits: per split,
//            (1/N) sum_i ||Log_{q_hat_i}(q_R,i)|| with q_hat_i the mean of P(q_R | x_R, q_L, x_L)
//            (eqs. 16-18); Tukey's box (box_statistics.hpp), beside every split's error.
//   Fig. 8b  the 12x12 correlation matrix of the pose Gaussian (footnote 3), its manifold blocks
//            x_L, omega_L, x_R, omega_R, and outlined in gray the correlations the reproduction
//            P(q_R | x_R, q_L, x_L) uses (omega_R against the three inputs).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "engine/typed/gaussian.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "scenes/scene_limits.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/errors.hpp"
#include "render/ticks.hpp"

namespace riemlab::figures {
namespace {

using Vec2 = Eigen::Vector2d;

std::string fixed(double x, int decimals = 3) { return style::number(x, decimals); }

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

// The far outliers, and whether their validation locations are absent from training (Sec. IV:
// "The far outliers ... correspond to combinations in which the workspace areas covered by the
// training set and validation set are disjoint").
struct OutlierCounts {
  int far = 0, far_disjoint = 0, near = 0, disjoint = 0;
  double far_low = 0.0, far_high = 0.0;
};

OutlierCounts count_outliers(const bimanual::CrossvalResult& result) {
  OutlierCounts c;
  for (const auto& o : result.box.outliers) {
    if (!o.far) {
      ++c.near;
      continue;
    }
    c.far_low = c.far == 0 ? o.value : std::min(c.far_low, o.value);
    c.far_high = c.far == 0 ? o.value : std::max(c.far_high, o.value);
    ++c.far;
    c.far_disjoint += result.splits[o.index].disjoint_locations;
  }
  for (const bimanual::SplitResult& split : result.splits) c.disjoint += split.disjoint_locations;
  return c;
}

const render::Color kBoxBlue = render::rgba(0.1f, 0.25f, 0.8f);
const render::Color kBoxFill = render::rgba(0.88f, 0.92f, 1.0f);
constexpr float kChartText = 20.0f;

// Text first: the title and headings at the top, the notes at the bottom, the legend two rows
// above them. Returns the legend's first row (the plot goes above it).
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

// The plot's place and its y axis: a round range holding every error.
struct BoxplotAxes {
  double lo = 0, hi = 1, step = 0.1;
  int decimals = 1;
  double L = 150, R = 990, T = 0, B = 0;
  double box_x = 0, strip_x = 0, half = 95;
  double py(double v) const { return B - (v - lo) / (hi - lo) * (B - T); }
};

BoxplotAxes boxplot_axes(const bimanual::BoxStatistics& box, double legend_top) {
  BoxplotAxes a;
  const render::Ticks ticks = render::round_ticks(box.minimum, box.maximum, 7);
  a.step = ticks.step > 0.0 ? ticks.step : 0.1;
  a.decimals = std::max(ticks.decimals, 1);
  a.lo = std::floor((box.minimum - 0.3 * a.step) / a.step) * a.step;
  a.hi = std::ceil((box.maximum + 0.3 * a.step) / a.step) * a.step;
  a.T = style::kTitleBottom + 2 * style::kHeadingPitch + 70;
  a.B = legend_top - 70;
  a.box_x = a.L + 0.32 * (a.R - a.L);
  a.strip_x = a.L + 0.75 * (a.R - a.L);
  return a;
}

void draw_boxplot_axes(Canvas& canvas, const BoxplotAxes& a) {
  const render::Color ink = palette::black;
  for (double v = a.lo; v <= a.hi + 1e-9 * a.step; v += a.step) {
    canvas.line({{a.L, a.py(v)}, {a.R, a.py(v)}}, palette::light_gray, 1.0f, 1);
    canvas.line({{a.L - 8, a.py(v)}, {a.L, a.py(v)}}, ink, 2.0f, 2);
    canvas.text(fixed(v, a.decimals), a.L - 14, a.py(v), kChartText, ink, 1.0, 0.5);
  }
  canvas.line({{a.L, a.T}, {a.L, a.B}, {a.R, a.B}}, ink, 2.0f, 2);
  canvas.text("rotation error (rad)", a.L, a.T - 18, kChartText, ink, 0.5, 1.0);
  canvas.text("boxplot", a.box_x, a.B + 14, kChartText, ink, 0.5, 0.0);
  canvas.text("every split", a.strip_x, a.B + 14, kChartText, ink, 0.5, 0.0);
}

// The box (MATLAB's style, as the paper's: blue box, red median, dashed whiskers, red +), every
// outlier a red +, set apart sideways where they would stack (so that they can be counted), a
// far one circled (⊕); the far outliers named beside a bracket. Returns the outliers' marks.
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

// Every split's error, spread sideways by a deterministic low-discrepancy jitter: orange where
// its validation locations are absent from training, circled red where it is a far outlier.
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

// The numbers of Fig. 7 beside the picture: the cross-validation, the axis, where things are.
void boxplot_numbers(Figure& fig, const bimanual::CrossvalResult& result, const OutlierCounts& c,
                     const BoxplotAxes& a, json::Value outlier_marks, const std::string& data_path) {
  fig.numbers.set("data", data_path);
  fig.numbers.set("crossval", bimanual::to_json(result));
  json::Value axis;
  axis.set("low", a.lo);
  axis.set("high", a.hi);
  axis.set("step", a.step);
  fig.numbers.set("y_axis_rad", std::move(axis));
  json::Value layout;  // where things are drawn, in the canvas's design pixels (fig_bimanual.hpp)
  layout.set("plot_left_top_right_bottom", json::Value::Array{a.L, a.T, a.R, a.B});
  layout.set("box_x", a.box_x);
  layout.set("box_half_width", a.half);
  layout.set("strip_x", a.strip_x);
  layout.set("box_fill_colour", to_json(Eigen::Vector3d(kBoxFill.head<3>().cast<double>())));
  layout.set("outlier_marks_x_y", std::move(outlier_marks));
  fig.numbers.set("layout_design_pixels", std::move(layout));
  fig.numbers.set("disjoint_split_count", c.disjoint);
  json::Value far_numbers;
  far_numbers.set("count", c.far);
  far_numbers.set("disjoint", c.far_disjoint);
  far_numbers.set("lowest", c.far_low);
  far_numbers.set("highest", c.far_high);
  far_numbers.set("lowest_over_median", c.far > 0 ? c.far_low / result.box.median : 0.0);
  far_numbers.set("paper", "median about 0.15 rad, far outliers 0.5-0.8 rad (Sec. IV)");
  fig.numbers.set("far_outliers", std::move(far_numbers));
}

}  // namespace

Figure boxplot_figure(const json::Value& config, const bimanual::CrossvalResult& result,
                      const std::string& data_path) {
  Canvas canvas;
  const OutlierCounts counts = count_outliers(result);
  const double legend_top = draw_boxplot_text(canvas, result, counts, data_path);
  const BoxplotAxes axes = boxplot_axes(result.box, legend_top);
  draw_boxplot_axes(canvas, axes);
  json::Value marks = draw_box(canvas, axes, result.box, counts);
  draw_strip(canvas, axes, result);

  Figure fig = make_figure(config, canvas.take(),
                           "Cross-validation (Sec. IV): the boxplot of the mean "
                           "rotation error of P(q_R | x_R, q_L, x_L) over every split "
                           "of the demonstrations into training and validation.");
  boxplot_numbers(fig, result, counts, axes, std::move(marks), data_path);
  std::vector<ConvergenceReport> mle, conditioning;
  for (const bimanual::SplitResult& split : result.splits) {
    ConvergenceReport r;
    r.iterations = split.mle_iterations;
    r.steps = split.mle_steps;
    r.converged = true;  // run_crossval throws for a loop that does not converge
    mle.push_back(r);
    r.iterations = split.max_condition_iterations;
    r.steps.clear();
    conditioning.push_back(r);
  }
  record_convergence(fig, "MLE", "the Gaussian on ℬ of each split's 800 training poses", mle, kBimanualMleNote);
  record_convergence(fig, "conditioning", "P(q_R | x_R, q_L, x_L) of each split (the most any sample took)",
                     conditioning);
  return fig;
}

Figure build_fig7(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const BimanualData data = read_bimanual_data(p);
  bimanual::CrossvalOptions options;
  if (const json::Value* v = p.find("demonstrations_per_location"))
    options.design.demonstrations_per_location = read_integer_in(*v, 1, 100);
  if (const json::Value* v = p.find("training_size"))
    options.design.training_size = read_integer_in(*v, 1, 1000);
  if (const json::Value* v = p.find("threads")) options.threads = read_integer_in(*v, 0, 256);
  // Every split is fitted and evaluated (about a millisecond each): bounded before any is.
  const int n = static_cast<int>(bimanual::select_crossval_demonstrations(
                                     data.demonstrations, options.design.demonstrations_per_location)
                                     .size());
  const int k = options.design.training_size;
  if (k < n) {
    std::string splits = "more than 2^64";
    bool too_many = true;
    try {
      const std::size_t count = bimanual::binomial(n, k);
      splits = std::to_string(count);
      too_many = count > static_cast<std::size_t>(scenes::kMaxFigureSplits);
    } catch (const DataError&) {  // C(n, k) overflows
    }
    if (too_many)
      throw json::TypeError(p.path() + ": training_size " + std::to_string(k) + " of " +
                            std::to_string(n) + " demonstrations makes C(" + std::to_string(n) +
                            ", " + std::to_string(k) + ") = " + splits + " splits, at most " +
                            std::to_string(scenes::kMaxFigureSplits));
  }
  return boxplot_figure(config, bimanual::run_crossval(data.demonstrations, options), data.path);
}

namespace {

// The cells of Fig. 8b: (r, c) spans [left + c cell, left + (c + 1) cell] x [top + r cell, ...].
struct MatrixGrid {
  double left = 150, top = 0, cell = 0;
  double cx(int c) const { return left + c * cell; }
  double cy(int r) const { return top + r * cell; }
};

constexpr float kNameSize = 24.0f;
const render::Color kOutline = render::rgba(0.3f, 0.3f, 0.32f);

// The 12 x 12 correlations in the diverging map, their values written if asked; the manifold
// blocks (black lines between them, their names and indices at the left and on top); the
// correlations the reproduction uses, outlined (the paper's gray rectangles).
void draw_correlations(Canvas& canvas, const MatrixGrid& g, const bimanual::PoseModelSummary& s, bool values) {
  const render::Color ink = palette::black, index_ink = palette::dark_gray;
  constexpr float kValueSize = style::kSmallestText, kIndexSize = style::kSmallestText;
  for (int r = 0; r < 12; ++r) {
    for (int c = 0; c < 12; ++c) {
      const double v = s.correlation(r, c);
      canvas.rectangle(g.cx(c), g.cy(r), g.cx(c + 1), g.cy(r + 1), style::diverging(v));
      if (values)
        canvas.text(fixed(v, 2), g.cx(c) + g.cell / 2, g.cy(r) + g.cell / 2, kValueSize,
                    style::light_text_on(v) ? palette::white : ink, 0.5, 0.5);
    }
  }
  const double left = g.left, top = g.top, right = g.cx(12), bottom = g.cy(12);
  canvas.line({{left, top}, {right, top}, {right, bottom}, {left, bottom}}, ink, 2.0f, 1, false, true);
  for (const bimanual::MatrixBlock& b : s.blocks) {
    if (b.offset > 0) {
      canvas.line({{g.cx(b.offset), top}, {g.cx(b.offset), bottom}}, ink, 3.0f, 1);
      canvas.line({{left, g.cy(b.offset)}, {right, g.cy(b.offset)}}, ink, 3.0f, 1);
    }
    std::string name = b.name;  // "x_L": x with the subscript L
    if (name.rfind("omega", 0) == 0) name = "ω" + name.substr(5);
    const double mid = b.offset + 0.5 * b.size;
    canvas.text(name, left - 36, g.cy(0) + mid * g.cell, kNameSize, ink, 1.0, 0.5);
    canvas.text(name, g.cx(0) + mid * g.cell, top - kIndexSize - 12, kNameSize, ink, 0.5, 1.0);
    for (int k = 0; k < b.size; ++k) {
      canvas.text(std::to_string(k + 1), left - 10, g.cy(b.offset + k) + g.cell / 2, kIndexSize, index_ink, 1.0, 0.5);
      canvas.text(std::to_string(k + 1), g.cx(b.offset + k) + g.cell / 2, top - 6, kIndexSize, index_ink, 0.5, 1.0);
    }
  }
  for (const bimanual::MatrixRectangle& q : s.reproduction_blocks)
    canvas.line({{g.cx(q.col), g.cy(q.row)}, {g.cx(q.col + q.cols), g.cy(q.row)},
                 {g.cx(q.col + q.cols), g.cy(q.row + q.rows)}, {g.cx(q.col), g.cy(q.row + q.rows)}},
                kOutline, 7.0f, 2, false, true);
}

// The colour bar right of the matrix, -1 (blue) to 1 (red), ticks at round values.
void draw_correlation_bar(Canvas& canvas, const MatrixGrid& g) {
  const render::Color ink = palette::black;
  const double top = g.top, bottom = g.cy(12);
  const double bx0 = g.cx(12) + 34, bx1 = bx0 + 32;
  constexpr int strips = 64;
  for (int i = 0; i < strips; ++i)
    canvas.rectangle(bx0, top + (bottom - top) * i / strips, bx1, top + (bottom - top) * (i + 1) / strips,
                     style::diverging(1.0 - 2.0 * (i + 0.5) / strips));
  canvas.line({{bx0, top}, {bx1, top}, {bx1, bottom}, {bx0, bottom}}, ink, 1.5f, 1, false, true);
  const render::Ticks ticks = render::round_ticks(-1.0, 1.0, 5);
  for (double v : ticks.values) {
    const double y = bottom - (v + 1.0) / 2.0 * (bottom - top);
    canvas.line({{bx1, y}, {bx1 + 8, y}}, ink, 1.5f, 1);
    canvas.text(fixed(v, ticks.decimals), bx1 + 12, y, 20.0f, ink, 0.0, 0.5);
  }
  canvas.text("ρ", 0.5 * (bx0 + bx1), top - 10, kNameSize, ink, 0.5, 1.0);
}

}  // namespace

Figure build_fig8b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const BimanualData data = read_bimanual_data(p);
  const bool values = p.contains("show_values") ? p["show_values"].as_bool() : true;
  const Estimate<bimanual::Bimanual> fit = fit_bimanual_model(data.demonstrations);
  const bimanual::PoseModelSummary s = bimanual::summarize_pose_model(fit.gaussian);

  Canvas canvas;
  render::Scene& scene = canvas.scene();
  style::add_title(scene, "Fig. 8b: correlations of the pose Gaussian on ℬ = ℝ³ × S³ × ℝ³ × S³");
  style::add_heading(scene, "ρ_{ij} = Σ_{ij} / (σ_iσ_j) over the tangent coordinates (x_L, ω_L, x_R, ω_R)");
  // Sec. IV: the left hand held horizontal, so its rotations about x2 and x3 correlate with nothing.
  double level = 0.0;
  for (int r : {4, 5})
    for (int c = 0; c < 12; ++c)
      if (c < 3 || c > 5) level = std::max(level, std::abs(s.correlation(r, c)));
  const double notes_top = style::add_notes(
      scene, {"on the block diagonal: within a manifold; off it: between manifolds",
              "the left hand held level: its ω_2, ω_3 have |ρ| ≤ " + fixed(level, 2) + " with every variable outside ω_L"});

  const double legend_y = notes_top - 34;
  MatrixGrid g;
  g.top = style::kTitleBottom + style::kHeadingPitch + 30 + kNameSize + 8 + style::kSmallestText + 6;
  g.cell = std::floor((legend_y - 40 - g.top) / 12.0);
  draw_correlations(canvas, g, s, values);
  draw_correlation_bar(canvas, g);
  // Legend of the outline.
  const double left = g.left;
  canvas.line({{left, legend_y - 12}, {left + 44, legend_y - 12}, {left + 44, legend_y + 12}, {left, legend_y + 12}},
              kOutline, 7.0f, 2, false, true);
  canvas.text("used by the reproduction P(q_R | x_R, q_L, x_L): ω_R against x_L, ω_L, x_R", left + 60, legend_y,
              22.0f, palette::black);

  Figure fig = make_figure(config, canvas.take(),
                           "The correlation matrix of the bimanual pose Gaussian "
                           "(Fig. 8b): manifold blocks, and in gray the blocks the "
                           "reproduction P(q_R | x_R, q_L, x_L) uses.");
  fig.numbers.set("data", data.path);
  fig.numbers.set("demonstrations", static_cast<int>(data.demonstrations.size()));
  fig.numbers.set("colormap", "diverging: -1 dark blue, 0 white, 1 dark red (figure_style.hpp)");
  json::Value layout;  // cell (r, c) spans [left + c cell, left + (c + 1) cell] x [top + r cell, ...]
  layout.set("left", g.left);
  layout.set("top", g.top);
  layout.set("cell", g.cell);
  fig.numbers.set("layout_design_pixels", std::move(layout));
  fig.numbers.set("outline_colour", to_json(Eigen::Vector3d(kOutline.head<3>().cast<double>())));
  const json::Value summary = bimanual::to_json(s);
  for (const char* key : {"blocks", "reproduction_blocks", "correlation", "covariance"})
    fig.numbers.set(key, summary[key]);
  fig.numbers.set("left_level_rotations_max_abs_correlation_outside_omega_L", level);
  record_convergence(fig, "MLE", "the Gaussian on ℬ of all 1,800 poses", {fit.report},
                     kBimanualMleNote);
  return fig;
}

}  // namespace riemlab::figures
