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

#include "app/figures/config_reader.hpp"
#include "app/figures/fig_bimanual.hpp"
#include "app/figures/figure_style.hpp"
#include "app/figures/figures.hpp"
#include "app/figures/numbers_json.hpp"
#include "app/figures/panel.hpp"
#include "engine/typed/gaussian.hpp"
#include "app/figures/sphere_drawing.hpp"
#include "app/scenes/scene_limits.hpp"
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

}  // namespace

Figure boxplot_figure(const json::Value& config, const bimanual::CrossvalResult& result,
                      const std::string& data_path) {
  const bimanual::BoxStatistics& box = result.box;
  const std::vector<double> errors = result.errors();
  const std::size_t n = result.demonstration_ids.size();
  const int training = result.design.training_size;
  Canvas canvas;
  render::Scene& scene = canvas.scene();
  const render::Color ink = palette::black;
  const render::Color box_blue = render::rgba(0.1f, 0.25f, 0.8f);
  const render::Color box_fill = render::rgba(0.88f, 0.92f, 1.0f);
  constexpr float kText = 20.0f;

  // The far outliers, and whether their validation locations are absent from training (Sec. IV:
  // "The far outliers ... correspond to combinations in which the workspace areas covered by the
  // training set and validation set are disjoint").
  int far = 0, far_disjoint = 0, near_count = 0, disjoint = 0;
  double far_low = 0.0, far_high = 0.0;
  for (const auto& o : box.outliers) {
    if (!o.far) {
      ++near_count;
      continue;
    }
    far_low = far == 0 ? o.value : std::min(far_low, o.value);
    far_high = far == 0 ? o.value : std::max(far_high, o.value);
    ++far;
    far_disjoint += result.splits[o.index].disjoint_locations;
  }
  for (const bimanual::SplitResult& split : result.splits) disjoint += split.disjoint_locations;

  // Text first: the title and headings at the top, the notes at the bottom; the plot between.
  style::add_title(scene, "Fig. 7: cross-validation, " + std::to_string(result.splits.size()) +
                              " train/validation splits");
  style::add_heading(scene, "each split: a Gaussian on ℬ fitted to " + std::to_string(training) +
                                " demonstrations, tested on the other " + std::to_string(n - training));
  style::add_heading(scene, "error: the mean over the validation samples of ‖Log_{q̂}(q_R)‖, q̂ = E[P(q_R | x_R, q_L, x_L)]",
                     -1.0f, 1);
  std::vector<std::string> notes;
  if (far > 0)
    notes.push_back("far outliers: " + std::to_string(far) + ", at " + style::range(fixed(far_low, 2), fixed(far_high, 2)) +
                    " rad (" + style::range(fixed(far_low / box.median, 1), fixed(far_high / box.median, 1)) +
                    " × the median), " + (far_disjoint == far ? "all" : std::to_string(far_disjoint) + " of them") +
                    " with validation locations absent from training. The paper: median about 0.15 rad, far outliers " +
                    style::range("0.5", "0.8") + " rad, from such splits; here " + fixed(box.median) + " and " +
                    style::range(fixed(far_low, 2), fixed(far_high, 2)) + " rad");
  notes.push_back("data: " + std::filesystem::path(data_path).filename().string() + ", " + std::to_string(n) +
                  " demonstrations (" + std::to_string(result.design.demonstrations_per_location) + " per location)");
  const double notes_top = style::add_notes(scene, notes);
  // The legend, two rows above the notes.
  const double ly1 = notes_top - 30, ly0 = ly1 - 34;
  plus_marker(canvas, 40, ly0, palette::red);
  canvas.text("outlier, beyond 1.5 IQR (" + std::to_string(near_count) + ")", 58, ly0, kText, ink);
  canvas.marker(470, ly0, palette::red, 20.0f, render::MarkerShape::ring, 3);
  plus_marker(canvas, 470, ly0, palette::red);
  canvas.text("far outlier, beyond 3 IQR (" + std::to_string(far) + ")", 492, ly0, kText, ink);
  canvas.marker(40, ly1, palette::gray, 8.0f);
  canvas.text("a split", 58, ly1, kText, ink);
  canvas.marker(470, ly1, palette::orange, 12.0f, render::MarkerShape::diamond, 3);
  canvas.text("validation locations absent from training (" + std::to_string(disjoint) + ")", 492, ly1, kText, ink);

  // The y axis: a round range holding every error.
  const render::Ticks ticks = render::round_ticks(box.minimum, box.maximum, 7);
  const double step = ticks.step > 0.0 ? ticks.step : 0.1;
  const double lo = std::floor((box.minimum - 0.3 * step) / step) * step;
  const double hi = std::ceil((box.maximum + 0.3 * step) / step) * step;
  const double L = 150, R = 990, T = style::kTitleBottom + 2 * style::kHeadingPitch + 70, B = ly0 - 70;
  const auto py = [&](double v) { return B - (v - lo) / (hi - lo) * (B - T); };
  const double box_x = L + 0.32 * (R - L), strip_x = L + 0.75 * (R - L), half = 95;

  // Axes, ticks and grid.
  for (double v = lo; v <= hi + 1e-9 * step; v += step) {
    canvas.line({{L, py(v)}, {R, py(v)}}, palette::light_gray, 1.0f, 1);
    canvas.line({{L - 8, py(v)}, {L, py(v)}}, ink, 2.0f, 2);
    canvas.text(fixed(v, std::max(ticks.decimals, 1)), L - 14, py(v), kText, ink, 1.0, 0.5);
  }
  canvas.line({{L, T}, {L, B}, {R, B}}, ink, 2.0f, 2);
  canvas.text("rotation error (rad)", L, T - 18, kText, ink, 0.5, 1.0);
  canvas.text("boxplot", box_x, B + 14, kText, ink, 0.5, 0.0);
  canvas.text("every split", strip_x, B + 14, kText, ink, 0.5, 0.0);

  // The box (MATLAB's style, as the paper's: blue box, red median, dashed whiskers, red +).
  const double x0 = box_x - half, x1 = box_x + half;
  canvas.rectangle(x0, py(box.upper_quartile), x1, py(box.lower_quartile), box_fill);
  canvas.line({{x0, py(box.upper_quartile)}, {x1, py(box.upper_quartile)}, {x1, py(box.lower_quartile)},
               {x0, py(box.lower_quartile)}}, box_blue, 3.0f, 2, false, true);
  canvas.line({{x0, py(box.median)}, {x1, py(box.median)}}, palette::red, 5.0f, 3);
  for (const auto& [from, to] : {std::pair{box.upper_quartile, box.upper_whisker},
                                 std::pair{box.lower_quartile, box.lower_whisker}}) {
    canvas.line({{box_x, py(from)}, {box_x, py(to)}}, ink, 2.0f, 1, true);
    canvas.line({{box_x - 0.4 * half, py(to)}, {box_x + 0.4 * half, py(to)}}, ink, 2.5f, 2);
  }
  // Every outlier a red +, set apart sideways where they would stack (so that they can be
  // counted); a far one circled (⊕).
  std::vector<double> outlier_y;
  for (const auto& o : box.outliers) outlier_y.push_back(py(o.value));
  const std::vector<double> dx = dodge(outlier_y, 18.0);
  json::Value outlier_marks;
  for (std::size_t k = 0; k < box.outliers.size(); ++k) {
    const double x = box_x + dx[k], y = outlier_y[k];
    plus_marker(canvas, x, y, palette::red);
    if (box.outliers[k].far) canvas.marker(x, y, palette::red, 20.0f, render::MarkerShape::ring, 3);
    outlier_marks.push_back(json::Value::Array{x, y});
  }
  // The far outliers named beside a bracket spanning them.
  if (far > 0) {
    const double bx = box_x + 24, top = py(far_high) - 6, bottom = py(far_low) + 6;
    canvas.line({{bx, top}, {bx + 8, top}, {bx + 8, bottom}, {bx, bottom}}, palette::red, 2.0f, 2);
    canvas.text("far outliers", bx + 18, 0.5 * (top + bottom), kText, palette::red, 0.0, 0.5);
  }
  place_side_labels(canvas,
                    {{py(box.median), "median " + fixed(box.median), palette::red},
                     {py(box.upper_quartile), "Q3 " + fixed(box.upper_quartile), box_blue},
                     {py(box.lower_quartile), "Q1 " + fixed(box.lower_quartile), box_blue},
                     {py(box.upper_whisker), "whisker " + fixed(box.upper_whisker), ink},
                     {py(box.lower_whisker), "whisker " + fixed(box.lower_whisker), ink}},
                    x1 + 14, 24, kText);

  // Every split's error, spread sideways by a deterministic low-discrepancy jitter: orange where
  // its validation locations are absent from training, circled red where it is a far outlier.
  std::vector<bool> is_far(result.splits.size(), false);
  for (const auto& o : box.outliers) is_far[o.index] = o.far;
  for (std::size_t i = 0; i < result.splits.size(); ++i) {
    const double u = std::fmod(0.5 + 0.6180339887 * static_cast<double>(i), 1.0);
    const bool d = result.splits[i].disjoint_locations;
    const double x = strip_x + 110 * (2 * u - 1), y = py(errors[i]);
    canvas.marker(x, y, d ? palette::orange : palette::gray, d ? 12.0f : 8.0f,
                  d ? render::MarkerShape::diamond : render::MarkerShape::disc, d ? 3 : 2);
    if (is_far[i]) canvas.marker(x, y, palette::red, 20.0f, render::MarkerShape::ring, 3);
  }

  Figure fig = make_figure(config, canvas.take(),
                           "Cross-validation (Sec. IV): the boxplot of the mean "
                           "rotation error of P(q_R | x_R, q_L, x_L) over every split "
                           "of the demonstrations into training and validation.");
  fig.numbers.set("data", data_path);
  fig.numbers.set("crossval", bimanual::to_json(result));
  json::Value axis;
  axis.set("low", lo);
  axis.set("high", hi);
  axis.set("step", step);
  fig.numbers.set("y_axis_rad", std::move(axis));
  json::Value layout;  // where things are drawn, in the canvas's design pixels (fig_bimanual.hpp)
  layout.set("plot_left_top_right_bottom", json::Value::Array{L, T, R, B});
  layout.set("box_x", box_x);
  layout.set("box_half_width", half);
  layout.set("strip_x", strip_x);
  layout.set("box_fill_colour", to_json(Eigen::Vector3d(box_fill.head<3>().cast<double>())));
  layout.set("outlier_marks_x_y", std::move(outlier_marks));
  fig.numbers.set("layout_design_pixels", std::move(layout));
  fig.numbers.set("disjoint_split_count", disjoint);
  json::Value far_numbers;
  far_numbers.set("count", far);
  far_numbers.set("disjoint", far_disjoint);
  far_numbers.set("lowest", far_low);
  far_numbers.set("highest", far_high);
  far_numbers.set("lowest_over_median", far > 0 ? far_low / box.median : 0.0);
  far_numbers.set("paper", "median about 0.15 rad, far outliers 0.5-0.8 rad (Sec. IV)");
  fig.numbers.set("far_outliers", std::move(far_numbers));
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

Figure build_fig8b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const BimanualData data = read_bimanual_data(p);
  const bool values = p.contains("show_values") ? p["show_values"].as_bool() : true;
  const Estimate<bimanual::Bimanual> fit = fit_bimanual_model(data.demonstrations);
  const bimanual::PoseModelSummary s = bimanual::summarize_pose_model(fit.gaussian);

  Canvas canvas;
  render::Scene& scene = canvas.scene();
  const render::Color ink = palette::black, index_ink = palette::dark_gray;
  constexpr float kValueSize = style::kSmallestText, kIndexSize = style::kSmallestText, kNameSize = 24.0f;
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
  constexpr double left = 150;
  const double top = style::kTitleBottom + style::kHeadingPitch + 30 + kNameSize + 8 + kIndexSize + 6;
  const double cell = std::floor((legend_y - 40 - top) / 12.0);
  const auto cx = [&](int c) { return left + c * cell; };
  const auto cy = [&](int r) { return top + r * cell; };

  json::Value cells;
  for (int r = 0; r < 12; ++r) {
    for (int c = 0; c < 12; ++c) {
      const double v = s.correlation(r, c);
      canvas.rectangle(cx(c), cy(r), cx(c + 1), cy(r + 1), style::diverging(v));
      if (values)
        canvas.text(fixed(v, 2), cx(c) + cell / 2, cy(r) + cell / 2, kValueSize,
                    style::light_text_on(v) ? palette::white : ink, 0.5, 0.5);
    }
  }
  // Manifold blocks: black lines between them, names at the left and on top.
  const double right = cx(12), bottom = cy(12);
  canvas.line({{left, top}, {right, top}, {right, bottom}, {left, bottom}}, ink, 2.0f, 1, false, true);
  for (const bimanual::MatrixBlock& b : s.blocks) {
    if (b.offset > 0) {
      canvas.line({{cx(b.offset), top}, {cx(b.offset), bottom}}, ink, 3.0f, 1);
      canvas.line({{left, cy(b.offset)}, {right, cy(b.offset)}}, ink, 3.0f, 1);
    }
    std::string name = b.name;  // "x_L": x with the subscript L
    if (name.rfind("omega", 0) == 0) name = "ω" + name.substr(5);
    const double mid = b.offset + 0.5 * b.size;
    canvas.text(name, left - 36, cy(0) + mid * cell, kNameSize, ink, 1.0, 0.5);
    canvas.text(name, cx(0) + mid * cell, top - kIndexSize - 12, kNameSize, ink, 0.5, 1.0);
    for (int k = 0; k < b.size; ++k) {
      canvas.text(std::to_string(k + 1), left - 10, cy(b.offset + k) + cell / 2, kIndexSize, index_ink, 1.0, 0.5);
      canvas.text(std::to_string(k + 1), cx(b.offset + k) + cell / 2, top - 6, kIndexSize, index_ink, 0.5, 1.0);
    }
  }
  // The correlations the reproduction uses (the paper's gray rectangles).
  const render::Color outline = render::rgba(0.3f, 0.3f, 0.32f);
  for (const bimanual::MatrixRectangle& q : s.reproduction_blocks)
    canvas.line({{cx(q.col), cy(q.row)}, {cx(q.col + q.cols), cy(q.row)}, {cx(q.col + q.cols), cy(q.row + q.rows)},
                 {cx(q.col), cy(q.row + q.rows)}}, outline, 7.0f, 2, false, true);

  // The colour bar, -1 (blue) to 1 (red), ticks at round values.
  const double bx0 = right + 34, bx1 = bx0 + 32;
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

  // Legend of the outline.
  canvas.line({{left, legend_y - 12}, {left + 44, legend_y - 12}, {left + 44, legend_y + 12}, {left, legend_y + 12}},
              outline, 7.0f, 2, false, true);
  canvas.text("used by the reproduction P(q_R | x_R, q_L, x_L): ω_R against x_L, ω_L, x_R", left + 60, legend_y,
              22.0f, ink);

  Figure fig = make_figure(config, canvas.take(),
                           "The correlation matrix of the bimanual pose Gaussian "
                           "(Fig. 8b): manifold blocks, and in gray the blocks the "
                           "reproduction P(q_R | x_R, q_L, x_L) uses.");
  fig.numbers.set("data", data.path);
  fig.numbers.set("demonstrations", static_cast<int>(data.demonstrations.size()));
  fig.numbers.set("colormap", "diverging: -1 dark blue, 0 white, 1 dark red (figure_style.hpp)");
  json::Value layout;  // cell (r, c) spans [left + c cell, left + (c + 1) cell] x [top + r cell, ...]
  layout.set("left", left);
  layout.set("top", top);
  layout.set("cell", cell);
  fig.numbers.set("layout_design_pixels", std::move(layout));
  fig.numbers.set("outline_colour", to_json(Eigen::Vector3d(outline.head<3>().cast<double>())));
  const json::Value summary = bimanual::to_json(s);
  for (const char* key : {"blocks", "reproduction_blocks", "correlation", "covariance"})
    fig.numbers.set(key, summary[key]);
  fig.numbers.set("left_level_rotations_max_abs_correlation_outside_omega_L", level);
  record_convergence(fig, "MLE", "the Gaussian on ℬ of all 1,800 poses", {fit.report},
                     kBimanualMleNote);
  return fig;
}

}  // namespace riemlab::figures
