// Fig. 7 of Sec. IV, the boxplot of the cross-validation errors over the C(12, 8) = 495 splits:
// per split, (1/N) sum_i ||Log_{q_hat_i}(q_R,i)|| with q_hat_i the mean of P(q_R | x_R, q_L, x_L)
// (eqs. 16-18); Tukey's box (box_statistics.hpp), beside every split's error. Drawn on a flat
// canvas (fig_bimanual.hpp) by crossval_boxplot.hpp; `riemlab crossval --boxplot` draws it from
// its own results (boxplot_figure).
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/crossval_boxplot.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/scene_limits.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/errors.hpp"

namespace riemlab::figures {
namespace {

using detail::BoxplotAxes;
using detail::OutlierCounts;
using detail::boxplot_axes;
using detail::draw_box;
using detail::draw_boxplot_axes;
using detail::draw_boxplot_text;
using detail::draw_strip;
using detail::kBoxFill;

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

// Fig. 7: {"data": CSV path, "demonstrations_per_location": 1-100 (2), "training_size": 1-1000
// (8), "threads": 0-256 (0: all cores)}.
struct BimanualCrossvalParameters final : FigureParametersOf<BimanualCrossvalParameters> {
  FigureHeader header;
  std::shared_ptr<const BimanualData> data;
  bimanual::CrossvalOptions options;
  bool threads_given = false;  // the file gave threads

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.scalar(parameter_path("demonstrations_per_location"),
             static_cast<double>(options.design.demonstrations_per_location));
    v.scalar(parameter_path("training_size"), static_cast<double>(options.design.training_size));
    if (threads_given) v.scalar(parameter_path("threads"), static_cast<double>(options.threads));
  }
};

}  // namespace

Figure boxplot_figure(const json::Value& config, const bimanual::CrossvalResult& result,
                      const std::string& data_path) {
  return boxplot_figure(read_header(config), result, data_path);
}

Figure boxplot_figure(const FigureHeader& header, const bimanual::CrossvalResult& result,
                      const std::string& data_path) {
  Canvas canvas;
  const OutlierCounts counts = count_outliers(result);
  const double legend_top = draw_boxplot_text(canvas, result, counts, data_path);
  const BoxplotAxes axes = boxplot_axes(result.box, legend_top);
  draw_boxplot_axes(canvas, axes);
  json::Value marks = draw_box(canvas, axes, result.box, counts);
  draw_strip(canvas, axes, result);

  Figure fig = make_figure(header, canvas.take(),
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

std::unique_ptr<FigureParameters> read_fig7(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<BimanualCrossvalParameters>();
  out->header = read_header(config);
  out->data = read_bimanual_data(p);
  bimanual::CrossvalOptions& options = out->options;
  if (const json::Value* v = p.find("demonstrations_per_location"))
    options.design.demonstrations_per_location = read_integer_in(*v, 1, 100);
  if (const json::Value* v = p.find("training_size"))
    options.design.training_size = read_integer_in(*v, 1, 1000);
  if (const json::Value* v = p.find("threads")) {
    options.threads = read_integer_in(*v, 0, 256);
    out->threads_given = true;
  }
  // Every split is fitted and evaluated (about a millisecond each): bounded before any is.
  const int n = static_cast<int>(bimanual::select_crossval_demonstrations(
                                     out->data->demonstrations, options.design.demonstrations_per_location)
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
  return out;
}

Figure BimanualCrossvalParameters::build() const {
  return boxplot_figure(header, bimanual::run_crossval(data->demonstrations, options), data->path);
}

}  // namespace riemlab::figures
