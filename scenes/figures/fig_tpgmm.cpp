// Fig. 5 (Sec. IV): the TP-GMM toy example on R x S^2 (engine/mixture/toy_example.hpp).
// (a) Four point-to-point demonstrations seen from two frames of reference (start: red, end:
//     blue), i.e. expressed in each frame's local coordinates, with the K = 3 GMM learnt in each
//     frame (the components' S^2 parts at 1 and 2 sigma).
// (b) The frames moved to a new start and a new end, each GMM moved with its frame (eqs. 26-27).
// (c) Time-based GMR in each frame (eqs. 19-25) gives a 'tube' of Gaussians P_j(x | t) per frame
//     (red, blue); their product at every time step (eqs. 12-15) is the reproduction (yellow).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/typed/condition.hpp"
#include "engine/mixture/toy_example.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;
using toy::TimeSphere;

const render::Color& frame_colour(std::size_t frame) {
  return frame == 0 ? palette::red : palette::blue;
}

// Fig. 5a-c: the toy example's options over its defaults (toy_example.hpp), every member optional:
// {"demonstrations": 1-50, "points_per_demonstration": 10-2000, "components": 1-10, "duration":
// 1e-3-1e3, "seed": 0-2^30, "nominal_start", "nominal_end": points, "endpoint_spread": 0-1, "bump":
// -2-2, "timing_variation": 0-0.5, "new_start", "new_end": points, "reproduction_steps": 2-2000},
// and for Fig. 5c "tube_every": 1-1000 (8), the steps between the tubes' drawn ellipses.
struct TpGmmToyParameters final : FigureParametersOf<TpGmmToyParameters> {
  enum class Panel { demonstrations, moved_frames, tubes };  // Fig. 5a, 5b, 5c

  FigureHeader header;
  Panel panel = Panel::demonstrations;
  toy::ToyExampleOptions options;
  // Whether the file gave each point.
  bool has_nominal_start = false, has_nominal_end = false, has_new_start = false, has_new_end = false;
  int tube_every = 8;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    if (has_nominal_start) v.point(parameter_path("nominal_start"), options.nominal_start);
    if (has_nominal_end) v.point(parameter_path("nominal_end"), options.nominal_end);
    if (has_new_start) v.point(parameter_path("new_start"), options.new_start);
    if (has_new_end) v.point(parameter_path("new_end"), options.new_end);
    v.scalar(parameter_path("demonstrations"), options.demonstrations);
    v.scalar(parameter_path("points_per_demonstration"), options.points_per_demonstration);
    v.scalar(parameter_path("components"), options.components);
    v.scalar(parameter_path("duration"), options.duration);
    v.scalar(parameter_path("seed"), static_cast<double>(options.seed));
    v.scalar(parameter_path("endpoint_spread"), options.endpoint_spread);
    v.scalar(parameter_path("bump"), options.bump);
    v.scalar(parameter_path("timing_variation"), options.timing_variation);
    v.scalar(parameter_path("reproduction_steps"), options.reproduction_steps);
    if (panel == Panel::tubes) v.scalar(parameter_path("tube_every"), tube_every);
  }

 private:
  Figure build_demonstrations() const;
  Figure build_moved_frames() const;
  Figure build_tubes() const;
};

// The parameters over the toy example's defaults, and which points the file gave.
void read_options(const json::Value& p, TpGmmToyParameters& out) {
  toy::ToyExampleOptions& o = out.options;
  // A point of S^2 the file may give; `given` says whether it did (only then is it a handle).
  const auto read_point = [&p](const char* key, Eigen::Vector3d& x, bool& given) {
    if (const json::Value* v = p.find(key)) {
      x = read_sphere_point(*v);
      given = true;
    }
  };
  if (const json::Value* v = p.find("demonstrations")) o.demonstrations = read_integer_in(*v, 1, 50);
  if (const json::Value* v = p.find("points_per_demonstration"))
    o.points_per_demonstration = read_integer_in(*v, 10, 2000);
  if (const json::Value* v = p.find("components")) o.components = read_integer_in(*v, 1, 10);
  if (const json::Value* v = p.find("duration")) o.duration = read_number_in(*v, 1e-3, 1e3);
  if (const json::Value* v = p.find("seed")) o.seed = static_cast<std::uint32_t>(read_integer_in(*v, 0, 1 << 30));
  read_point("nominal_start", o.nominal_start, out.has_nominal_start);
  read_point("nominal_end", o.nominal_end, out.has_nominal_end);
  if (const json::Value* v = p.find("endpoint_spread")) o.endpoint_spread = read_number_in(*v, 0, 1);
  if (const json::Value* v = p.find("bump")) o.bump = read_number_in(*v, -2, 2);
  if (const json::Value* v = p.find("timing_variation")) o.timing_variation = read_number_in(*v, 0, 0.5);
  read_point("new_start", o.new_start, out.has_new_start);
  read_point("new_end", o.new_end, out.has_new_end);
  if (const json::Value* v = p.find("reproduction_steps")) o.reproduction_steps = read_integer_in(*v, 2, 2000);
}

std::unique_ptr<TpGmmToyParameters> read_toy(const json::Value& config, TpGmmToyParameters::Panel panel) {
  auto out = std::make_unique<TpGmmToyParameters>();
  out->header = read_header(config);
  out->panel = panel;
  read_options(config["parameters"], *out);
  return out;
}

// Whether two option sets learn the same models (every option learn_toy_example reads that the
// scene file can set; the EM and reproduction settings are the defaults).
bool same_learning(const toy::ToyExampleOptions& a, const toy::ToyExampleOptions& b) {
  return a.demonstrations == b.demonstrations &&
         a.points_per_demonstration == b.points_per_demonstration &&
         a.components == b.components && a.duration == b.duration && a.seed == b.seed &&
         a.nominal_start == b.nominal_start && a.nominal_end == b.nominal_end &&
         a.endpoint_spread == b.endpoint_spread && a.bump == b.bump &&
         a.timing_variation == b.timing_variation;
}

// The toy example for these options. The explorer rebuilds the figure on every frame of a drag of
// the new start or end frame; that needs no new EM, so the models learnt last are kept and only
// the reproduction is redone (the result equals make_toy_example(options)).
toy::ToyExample toy_example(const toy::ToyExampleOptions& options) {
  static std::optional<std::pair<toy::ToyExampleOptions, toy::ToyExample>> learnt;
  if (!learnt || !same_learning(learnt->first, options))
    learnt.emplace(options, toy::learn_toy_example(options));
  toy::ToyExample out = learnt->second;
  toy::reproduce_toy_example(out, options);
  return out;
}

Vec3 sphere_part(const TimeSphere::Point& x) { return x.tail<3>(); }

// A frame on S^2: its origin and its local axes, basis(b) * A (red: the first, along the
// direction of travel; green: the second).
void draw_frame(render::Scene& scene, const TaskParameters<TimeSphere>& frame, const render::Color& colour) {
  const Vec3 b = sphere_part(frame.b());
  const Eigen::Matrix<double, 3, 2> axes = S2::tangent_basis(b) * frame.a().bottomRightCorner<2, 2>();
  add_arrow(scene, b, 0.25 * axes.col(0), palette::black, 5.0f);
  add_arrow(scene, b, 0.25 * axes.col(1), palette::gray, 4.0f);
  scene.markers.push_back(marker(b, colour, 18.0f, render::MarkerShape::square));
}

void draw_gmm(render::Scene& scene, const Gmm<TimeSphere>& gmm, const render::Color& colour) {
  for (const Gaussian<TimeSphere>& component : gmm.components()) {
    const Gaussian<S2> spatial = marginal<1>(component);
    scene.polylines.push_back(polyline(sphere_ellipse(spatial, 1.0), colour, 4.0f, false, true));
    scene.polylines.push_back(polyline(sphere_ellipse(spatial, 2.0), colour, 2.0f, true, true));
    scene.markers.push_back(marker(spatial.mean(), colour, 11.0f));
  }
}

void draw_path(render::Scene& scene, const std::vector<TimeSphere::Point>& points,
               const render::Color& colour, float width) {
  std::vector<Eigen::Vector3f> line;
  for (const TimeSphere::Point& x : points) line.push_back(to_float(sphere_part(x)));
  scene.polylines.push_back(polyline(std::move(line), colour, width));
}

json::Value gmm_numbers(const Gmm<TimeSphere>& gmm) {
  json::Value out;
  json::Value priors, components;
  for (double p : gmm.priors()) priors.push_back(p);
  for (const Gaussian<TimeSphere>& g : gmm.components()) components.push_back(to_json(g));
  out.set("priors", std::move(priors));
  out.set("components", std::move(components));
  return out;
}

json::Value frame_numbers(const TaskParameters<TimeSphere>& f) {
  json::Value out;
  out.set("A", to_json(f.a()));
  out.set("b", to_json(f.b()));
  return out;
}

Figure start(const FigureHeader& header, const std::string& caption) {
  Figure fig = make_figure(header, std::vector<render::Scene>{}, caption);
  fig.numbers.set("manifold", TimeSphere::name() + " (t, x, y, z); tangent (dt, v1, v2)");
  return fig;
}

}  // namespace

std::unique_ptr<FigureParameters> read_fig5a(const json::Value& config) {
  return read_toy(config, TpGmmToyParameters::Panel::demonstrations);
}

std::unique_ptr<FigureParameters> read_fig5b(const json::Value& config) {
  return read_toy(config, TpGmmToyParameters::Panel::moved_frames);
}

std::unique_ptr<FigureParameters> read_fig5c(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = read_toy(config, TpGmmToyParameters::Panel::tubes);
  if (p.contains("tube_every")) out->tube_every = read_integer_in(p["tube_every"], 1, 1000);
  return out;
}

Figure TpGmmToyParameters::build() const {
  if (panel == Panel::demonstrations) return build_demonstrations();
  if (panel == Panel::moved_frames) return build_moved_frames();
  return build_tubes();
}

Figure TpGmmToyParameters::build_demonstrations() const {
  const toy::ToyExample toy = toy_example(options);
  Figure fig = start(header, "TP-GMM toy example: the demonstrations seen from the start frame "
                             "(left, red) and the end frame (right, blue), with the K = 3 GMM "
                             "learnt in each frame.");
  const std::size_t per_demo = toy.demonstrations.front().size();
  json::Value frames;
  for (std::size_t j = 0; j < toy.local_models.size(); ++j) {
    const std::vector<TimeSphere::Point>& data = toy.local_data[j];
    std::vector<Vec3> focus;
    for (std::size_t i = 0; i < data.size(); i += 10) focus.push_back(sphere_part(data[i]));
    render::Scene scene =
        make_panel(header, j == 0 ? figure_title(header, "TP-GMM on S² × ℝ, demonstrations and a GMM (K = 3) per frame") : "",
                   focus, static_cast<int>(j));
    style::add_heading(scene, j == 0 ? "seen from the start frame (red)" : "seen from the end frame (blue)", 512.0f);
    for (std::size_t d = 0; d * per_demo < data.size(); ++d)
      draw_path(scene, std::vector<TimeSphere::Point>(data.begin() + d * per_demo, data.begin() + (d + 1) * per_demo),
                palette::gray, 3.0f);
    draw_gmm(scene, toy.local_models[j], frame_colour(j));
    draw_frame(scene, TaskParameters<TimeSphere>::translation(TimeSphere::origin()), frame_colour(j));
    if (j == 0)
      style::add_notes(scene, {"gray: the four demonstrations in the frame's coordinates; ellipses: 1 and 2 σ of each "
                               "component's S² part"});
    else
      style::add_notes(scene, {"square: the frame's origin; black: its first axis (along the motion), gray: its second"});
    fig.panels.push_back(std::move(scene));

    json::Value f = gmm_numbers(toy.local_models[j]);
    const EmReport& em = toy.em_reports[j];
    json::Value report;
    report.set("steps", em.steps);
    report.set("converged", em.converged());
    report.set("summary", em.to_string());
    report.set("average_log_likelihood", em.average_log_likelihood.empty() ? 0.0 : em.average_log_likelihood.back());
    f.set("em", std::move(report));
    frames.push_back(std::move(f));
  }
  fig.aspect = 2.0;
  fig.framing = {{0, 1}};
  ConvergenceRecord em;
  em.operation = "EM";
  em.what = "EM of the K = 3 GMM in each frame (M steps; each a weighted MLE per component)";
  for (const EmReport& r : toy.em_reports) {
    em.iterations.push_back(r.steps);
    em.converged += r.converged();
  }
  em.note = "EM steps are not Gauss-Newton iterations: EM stops when the average log-likelihood changes by "
            "less than 10⁻⁵, which on these curve-like data takes tens of steps; the Gauss-Newton loops of "
            "its M steps are not reported by the engine";
  fig.convergence.push_back(std::move(em));
  fig.numbers.set("demonstrations", static_cast<int>(toy.demonstrations.size()));
  fig.numbers.set("points_per_demonstration", static_cast<int>(per_demo));
  fig.numbers.set("local_models", std::move(frames));
  return fig;
}

Figure TpGmmToyParameters::build_moved_frames() const {
  const toy::ToyExample toy = toy_example(options);
  Figure fig = start(header, "TP-GMM toy example: the frames moved to a new start and end, each "
                             "GMM moved with its frame (eqs. 26-27): start red, end blue.");
  const Vec3 s = sphere_part(toy.new_frames[0].b()), e = sphere_part(toy.new_frames[1].b());
  std::vector<Vec3> focus{s, e};
  for (const Gmm<TimeSphere>& g : toy.reproduction.global_models)
    for (const Gaussian<TimeSphere>& c : g.components()) focus.push_back(sphere_part(c.mean()));
  render::Scene scene = make_panel(header, figure_title(header, "TP-GMM, the frames and their GMMs moved"), focus);
  json::Value frames, models;
  for (std::size_t j = 0; j < toy.new_frames.size(); ++j) {
    draw_gmm(scene, toy.reproduction.global_models[j], frame_colour(j));
    draw_frame(scene, toy.new_frames[j], frame_colour(j));
    frames.push_back(frame_numbers(toy.new_frames[j]));
    models.push_back(gmm_numbers(toy.reproduction.global_models[j]));
  }
  scene.labels.push_back(label("start", s, style::kLabelSize, palette::red));
  scene.labels.push_back(label("end", e, style::kLabelSize, palette::blue));
  style::add_notes(scene, {"each GMM moved with its frame by " + style::eqs(26, 27) +
                           ": start red, end blue; black: each frame's first axis"});
  fig.panels.push_back(std::move(scene));
  fig.framing = {{0}};
  fig.numbers.set("new_frames", std::move(frames));
  fig.numbers.set("global_models", std::move(models));
  return fig;
}

Figure TpGmmToyParameters::build_tubes() const {
  const toy::ToyExample toy = toy_example(options);
  const int every = tube_every;
  Figure fig = start(header, "TP-GMM toy example: GMR in each frame gives a tube of Gaussians "
                             "P_j(x | t) (start red, end blue); their product at each t is the "
                             "reproduction (yellow).");
  const Vec3 s = sphere_part(toy.new_frames[0].b()), e = sphere_part(toy.new_frames[1].b());
  const auto& gmr = toy.reproduction.frame_gmr;
  const auto& product = toy.reproduction.product;
  std::vector<Vec3> focus{s, e};
  for (const Estimate<S2>& step : product) focus.push_back(step.gaussian.mean());
  render::Scene scene = make_panel(header, figure_title(header, "TP-GMM, GMR per frame and the product"), focus);
  for (std::size_t j = 0; j < gmr.size(); ++j) {
    std::vector<Eigen::Vector3f> centre;
    for (std::size_t k = 0; k < gmr[j].size(); ++k) {
      const Gaussian<S2>& g = gmr[j][k].gaussian;
      centre.push_back(to_float(g.mean()));
      if (k % every == 0 || k + 1 == gmr[j].size())
        scene.polylines.push_back(polyline(sphere_ellipse(g, 1.0), frame_colour(j), 2.0f, false, true));
    }
    scene.polylines.push_back(polyline(std::move(centre), frame_colour(j), 2.0f));
    draw_frame(scene, toy.new_frames[j], frame_colour(j));
  }
  std::vector<Eigen::Vector3f> reproduction;
  json::Value steps;
  int converged = 0;
  for (std::size_t k = 0; k < product.size(); ++k) {
    const Gaussian<S2>& g = product[k].gaussian;
    reproduction.push_back(to_float(g.mean()));
    if (k % every == 0 || k + 1 == product.size())
      scene.polylines.push_back(polyline(sphere_ellipse(g, 1.0), palette::yellow, 3.5f, false, true));
    converged += product[k].report.converged;
    json::Value step;
    step.set("t", toy.times[k]);
    step.set("product", to_json(g));
    step.set("product_iterations", product[k].report.iterations);
    step.set("product_converged", product[k].report.converged);
    json::Value tubes;
    for (std::size_t j = 0; j < gmr.size(); ++j) tubes.push_back(to_json(gmr[j][k].gaussian));
    step.set("frames", std::move(tubes));
    steps.push_back(std::move(step));
  }
  scene.polylines.push_back(polyline(std::move(reproduction), palette::yellow, 7.0f));
  style::add_notes(scene, {"GMR P_j(x | t) in each frame (" + style::eqs(19, 25) + "): start red, end blue; their "
                           "product at each t (" + style::eqs(12, 15) + "): yellow"});
  fig.panels.push_back(std::move(scene));
  fig.framing = {{0}};
  std::vector<ConvergenceReport> gmr_reports, product_reports;
  for (const auto& frame : gmr)
    for (const auto& step : frame) gmr_reports.push_back(step.mean_report);
  for (const Estimate<S2>& step : product) product_reports.push_back(step.report);
  record_convergence(fig, "GMR", "the iterated weighted mean (" + style::eqs(22, 23) + ") in each frame at every time step",
                     gmr_reports);
  record_convergence(fig, "product", "the product of the two frames' Gaussians at every time step", product_reports);
  fig.numbers.set("new_start", to_json(s));
  fig.numbers.set("new_end", to_json(e));
  fig.numbers.set("distance_first_mean_to_new_start", S2::distance(product.front().gaussian.mean(), s));
  fig.numbers.set("distance_last_mean_to_new_end", S2::distance(product.back().gaussian.mean(), e));
  fig.numbers.set("steps", std::move(steps));
  fig.numbers.set("product_converged_count", converged);
  fig.numbers.set("step_count", static_cast<int>(product.size()));
  return fig;
}

}  // namespace riemlab::figures
