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
#include "app/figures/figures.hpp"
#include "app/figures/numbers_json.hpp"
#include "app/figures/panel.hpp"
#include "engine/typed/gaussian.hpp"
#include "app/figures/sphere_drawing.hpp"
#include "app/scenes/scene_limits.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/errors.hpp"

namespace riemlab::figures {
namespace {

using Vec2 = Eigen::Vector2d;

std::string fixed(double x, int decimals = 3) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  return buffer;
}

// A round tick step (1, 2, 2.5 or 5 times a power of ten) near span / 6.
double tick_step(double span) {
  const double raw = std::max(span, 1e-12) / 6.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

// Enough decimals to write every multiple of `step` exactly (0.025: 3).
int decimals_for(double step) {
  for (int d = 0; d < 6; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return d;
  }
  return 6;
}

// Labels at the right of the box, pushed apart vertically so that none overlap.
struct SideLabel {
  double y;
  std::string text;
  render::Color colour;
};
void place_side_labels(Canvas& canvas, std::vector<SideLabel> labels, double x, double gap) {
  std::sort(labels.begin(), labels.end(), [](const SideLabel& a, const SideLabel& b) { return a.y < b.y; });
  for (std::size_t i = 1; i < labels.size(); ++i)
    labels[i].y = std::max(labels[i].y, labels[i - 1].y + gap);
  for (const SideLabel& l : labels) canvas.text(l.text, x, l.y, 18.0f, l.colour, 0.0, 0.5);
}

void plus_marker(Canvas& canvas, double x, double y, const render::Color& colour) {
  canvas.line({{x - 8, y}, {x + 8, y}}, colour, 3.0f, 3);
  canvas.line({{x, y - 8}, {x, y + 8}}, colour, 3.0f, 3);
}

}  // namespace

Figure boxplot_figure(const json::Value& config, const bimanual::CrossvalResult& result,
                      const std::string& data_path) {
  const bimanual::BoxStatistics& box = result.box;
  const std::vector<double> errors = result.errors();
  const std::size_t n = result.demonstration_ids.size();
  const int training = result.design.training_size;

  // The y axis: a round range holding every error.
  const double step = tick_step(box.maximum - box.minimum);
  const double lo = std::floor((box.minimum - 0.3 * step) / step) * step;
  const double hi = std::ceil((box.maximum + 0.3 * step) / step) * step;
  constexpr double L = 170, R = 980, T = 170, B = 830;
  const auto py = [&](double v) { return B - (v - lo) / (hi - lo) * (B - T); };
  const double box_x = L + 0.32 * (R - L), strip_x = L + 0.75 * (R - L), half = 95;

  Canvas canvas;
  const render::Color ink = palette::black;
  const render::Color box_blue = render::rgba(0.1f, 0.25f, 0.8f);
  const render::Color box_fill = render::rgba(0.88f, 0.92f, 1.0f);
  canvas.text("Fig. 7: cross-validation, " + std::to_string(result.splits.size()) + " train/validation splits", 24, 42,
              28.0f, ink, 0.0, 1.0);
  canvas.text("each split: a Gaussian on ℝ³ × S³ × ℝ³ × S³ fitted to " + std::to_string(training) +
                  " demonstrations, tested on the other " + std::to_string(n - training),
              24, 80, 19.0f, palette::gray, 0.0, 1.0);
  canvas.text("error (rad): mean over the validation samples of ‖Log_{q̂}(q_R)‖, q̂ = E[P(q_R | x_R, q_L, x_L)]",
              24, 110, 19.0f, palette::gray, 0.0, 1.0);

  // Axes, ticks and grid.
  for (double v = lo; v <= hi + 1e-9 * step; v += step) {
    canvas.line({{L, py(v)}, {R, py(v)}}, palette::light_gray, 1.0f, 1);
    canvas.line({{L - 8, py(v)}, {L, py(v)}}, ink, 2.0f, 2);
    canvas.text(fixed(v, decimals_for(step)), L - 14, py(v), 18.0f, ink, 1.0, 0.5);
  }
  canvas.line({{L, T}, {L, B}, {R, B}}, ink, 2.0f, 2);
  canvas.text("rotation error (rad)", L, T - 16, 18.0f, ink, 0.5, 1.0);
  canvas.text("boxplot", box_x, B + 14, 18.0f, ink, 0.5, 0.0);
  canvas.text("every split", strip_x, B + 14, 18.0f, ink, 0.5, 0.0);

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
  // The far outliers, and whether their validation locations are absent from training (Sec. IV:
  // "The far outliers ... correspond to combinations in which the workspace areas covered by the
  // training set and validation set are disjoint").
  int far = 0, far_disjoint = 0;
  double far_low = 0.0, far_high = 0.0;
  for (const auto& o : box.outliers) {
    plus_marker(canvas, box_x, py(o.value), palette::red);
    if (!o.far) continue;
    canvas.marker(box_x, py(o.value), palette::red, 20.0f, render::MarkerShape::ring, 3);
    far_low = far == 0 ? o.value : std::min(far_low, o.value);
    far_high = far == 0 ? o.value : std::max(far_high, o.value);
    ++far;
    far_disjoint += result.splits[o.index].disjoint_locations;
  }
  std::vector<SideLabel> side = {{py(box.median), "median " + fixed(box.median), palette::red},
                                 {py(box.upper_quartile), "Q3 " + fixed(box.upper_quartile), box_blue},
                                 {py(box.lower_quartile), "Q1 " + fixed(box.lower_quartile), box_blue},
                                 {py(box.upper_whisker), "whisker " + fixed(box.upper_whisker), ink},
                                 {py(box.lower_whisker), "whisker " + fixed(box.lower_whisker), ink}};
  if (far > 0) side.push_back({py(far_high), "far outliers", palette::red});
  place_side_labels(canvas, side, x1 + 14, 24);

  // Every split's error, spread sideways by a deterministic low-discrepancy jitter.
  int disjoint = 0;
  for (std::size_t i = 0; i < result.splits.size(); ++i) {
    const double u = std::fmod(0.5 + 0.6180339887 * static_cast<double>(i), 1.0);
    const bool d = result.splits[i].disjoint_locations;
    disjoint += d;
    canvas.marker(strip_x + 110 * (2 * u - 1), py(errors[i]), d ? palette::orange : palette::gray,
                  d ? 11.0f : 7.0f, d ? render::MarkerShape::diamond : render::MarkerShape::disc, d ? 3 : 2);
  }

  // Legend, two rows.
  const double ly = 905;
  plus_marker(canvas, 40, ly, palette::red);
  canvas.text("outlier (beyond 1.5 IQR)", 58, ly, 18.0f, ink);
  canvas.marker(330, ly, palette::red, 20.0f, render::MarkerShape::ring, 3);
  plus_marker(canvas, 330, ly, palette::red);
  canvas.text("far outlier (beyond 3 IQR)", 352, ly, 18.0f, ink);
  canvas.marker(40, ly + 34, palette::gray, 7.0f);
  canvas.text("a split", 58, ly + 34, 18.0f, ink);
  canvas.marker(330, ly + 34, palette::orange, 11.0f, render::MarkerShape::diamond, 3);
  canvas.text("a split whose validation locations are absent from training (" + std::to_string(disjoint) + ")",
              352, ly + 34, 18.0f, ink);
  if (far > 0) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "far outliers: %d, at %.2f-%.2f rad (%.1f-%.1f × the median); %d of them with validation "
                  "locations absent from training",
                  far, far_low, far_high, far_low / box.median, far_high / box.median, far_disjoint);
    canvas.text(text, 24, ly + 68, 18.0f, far_disjoint == far ? palette::orange : ink);
  }
  canvas.text("data: " + std::filesystem::path(data_path).filename().string() + ", " +
                  std::to_string(n) + " demonstrations (" +
                  std::to_string(result.design.demonstrations_per_location) + " per location)",
              24, 1006, 16.0f, palette::gray, 0.0, 0.5);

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
  fig.numbers.set("layout_design_pixels", std::move(layout));
  fig.numbers.set("disjoint_split_count", disjoint);
  json::Value far_numbers;
  far_numbers.set("count", far);
  far_numbers.set("disjoint", far_disjoint);
  far_numbers.set("lowest", far_low);
  far_numbers.set("highest", far_high);
  far_numbers.set("lowest_over_median", far > 0 ? far_low / box.median : 0.0);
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
  record_convergence(fig, "MLE", "the Gaussian on B of each split's 800 training poses", mle, kBimanualMleNote);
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
  const render::Colormap map = render::Colormap::paper;

  constexpr double left = 170, top = 190, cell = 54;
  const auto cx = [&](int c) { return left + c * cell; };
  const auto cy = [&](int r) { return top + r * cell; };
  Canvas canvas;
  const render::Color ink = palette::black;
  canvas.text("Fig. 8b: correlations of the pose Gaussian on ℬ = ℝ³ × S³ × ℝ³ × S³", 24, 42, 28.0f, ink, 0.0, 1.0);
  canvas.text("ρ_{ij} = Σ_{ij} / (σ_iσ_j) over the tangent coordinates (dx_L, ω_L, dx_R, ω_R)",
              24, 80, 19.0f, palette::gray, 0.0, 1.0);

  json::Value cells;
  for (int r = 0; r < 12; ++r) {
    for (int c = 0; c < 12; ++c) {
      const double v = s.correlation(r, c);
      const float t = static_cast<float>((v + 1.0) / 2.0);
      const Eigen::Vector3f rgb = render::colormap(map, t);
      canvas.rectangle(cx(c), cy(r), cx(c + 1), cy(r + 1), render::rgba(rgb.x(), rgb.y(), rgb.z()));
      if (values)
        canvas.text(fixed(v, 2), cx(c) + cell / 2, cy(r) + cell / 2, 14.0f,
                    t < 0.25f || t > 0.8f ? palette::white : ink, 0.5, 0.5);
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
    canvas.text(name, left - 34, cy(0) + mid * cell, 22.0f, ink, 1.0, 0.5);
    canvas.text(name, cx(0) + mid * cell, top - 30, 22.0f, ink, 0.5, 1.0);
    for (int k = 0; k < b.size; ++k) {
      canvas.text(std::to_string(k + 1), left - 10, cy(b.offset + k) + cell / 2, 15.0f, palette::gray, 1.0, 0.5);
      canvas.text(std::to_string(k + 1), cx(b.offset + k) + cell / 2, top - 6, 15.0f, palette::gray, 0.5, 1.0);
    }
  }
  // The correlations the reproduction uses (the paper's gray rectangles).
  const render::Color outline = render::rgba(0.3f, 0.3f, 0.32f);
  for (const bimanual::MatrixRectangle& q : s.reproduction_blocks)
    canvas.line({{cx(q.col), cy(q.row)}, {cx(q.col + q.cols), cy(q.row)}, {cx(q.col + q.cols), cy(q.row + q.rows)},
                 {cx(q.col), cy(q.row + q.rows)}}, outline, 7.0f, 2, false, true);

  // The colour bar, -1 (blue) to 1 (red).
  constexpr double bx0 = 870, bx1 = 902;
  constexpr int strips = 64;
  for (int i = 0; i < strips; ++i) {
    const Eigen::Vector3f rgb = render::colormap(map, 1.0f - (i + 0.5f) / strips);
    canvas.rectangle(bx0, top + (bottom - top) * i / strips, bx1, top + (bottom - top) * (i + 1) / strips,
                     render::rgba(rgb.x(), rgb.y(), rgb.z()));
  }
  canvas.line({{bx0, top}, {bx1, top}, {bx1, bottom}, {bx0, bottom}}, ink, 1.5f, 1, false, true);
  for (double v : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const double y = bottom - (v + 1.0) / 2.0 * (bottom - top);
    canvas.line({{bx1, y}, {bx1 + 8, y}}, ink, 1.5f, 1);
    canvas.text(fixed(v, 1), bx1 + 12, y, 18.0f, ink, 0.0, 0.5);
  }
  canvas.text("ρ", 0.5 * (bx0 + bx1), top - 10, 22.0f, ink, 0.5, 1.0);

  // Legend.
  const double ly = bottom + 48;
  canvas.line({{left, ly - 12}, {left + 44, ly - 12}, {left + 44, ly + 12}, {left, ly + 12}}, outline, 7.0f,
              2, false, true);
  canvas.text("used by the reproduction P(q_R | x_R, q_L, x_L): ω_R against x_L, ω_L, x_R",
              left + 60, ly, 18.0f, ink);
  canvas.text("on the block diagonal: within a manifold; off it: between manifolds", left + 60, ly + 36,
              18.0f, palette::gray);
  // Sec. IV: the left hand held horizontal, so its rotations about x2 and x3 correlate with nothing.
  double level = 0.0;
  for (int r : {4, 5})
    for (int c = 0; c < 12; ++c)
      if (c < 3 || c > 5) level = std::max(level, std::abs(s.correlation(r, c)));
  canvas.text("the left hand held level: its ω_2, ω_3 have |ρ| ≤ " + fixed(level, 2) +
                  " with every variable outside ω_L",
              left + 60, ly + 72, 18.0f, palette::gray);

  Figure fig = make_figure(config, canvas.take(),
                           "The correlation matrix of the bimanual pose Gaussian "
                           "(Fig. 8b): manifold blocks, and in gray the blocks the "
                           "reproduction P(q_R | x_R, q_L, x_L) uses.");
  fig.numbers.set("data", data.path);
  fig.numbers.set("demonstrations", static_cast<int>(data.demonstrations.size()));
  fig.numbers.set("colormap", std::string(render::colormap_name(map)) + ": -1 blue, 0 green, 1 red");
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
  record_convergence(fig, "MLE", "the Gaussian on B of all 1,800 poses", {fit.report},
                     kBimanualMleNote);
  return fig;
}

}  // namespace riemlab::figures
