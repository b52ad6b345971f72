// Fig. 9 (Sec. V): conditioning N(x | t) of a joint Gaussian on R x S^2 (eqs. 16-18, Table II row
// 3), for t over a range, with and without parallel transport. Shown on the output manifold S^2:
// the marginal N(x) in gray (its 1- and 2-sigma contours); the conditioned means without
// transport (Lambda in place of Lambda||, as in previous work) in blue, which leave the geodesic
// through their outer points (dashed blue); with transport (Lambda||) in yellow, which lie on a
// geodesic: with a Euclidean input the loop reaches Exp_muO(Sigma_OI Sigma_II^-1 (t - mu_t)).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/typed/condition.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"

namespace riemlab::figures {
namespace {

using TimeSphere = Product<R1, S2>;
using Vec3 = Eigen::Vector3d;

// Fig. 9: {"joint": {"mean": {"t": number, "x": point}, "covariance": 3 x 3 in (t, v1, v2)},
// "t_range": [t_min, t_max], "steps": 3-200}.
struct JointConditioningParameters final : FigureParametersOf<JointConditioningParameters> {
  FigureHeader header;
  double t = 0.0;  // the joint's mean: (t, x)
  Vec3 x;
  Eigen::Matrix3d covariance;
  double t_min = 0.0, t_max = 1.0;
  int steps = 3;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.point("parameters.joint.mean.x", x);
    v.scalar(parameter_path("steps"), steps);
    v.conditioning(t, x, covariance, t_min, t_max, steps);
  }

  Gaussian<TimeSphere> joint() const {
    TimeSphere::Point mean;
    mean[0] = t;
    mean.tail<3>() = x;
    return Gaussian<TimeSphere>(mean, covariance);
  }
};

// Angle from p to the great circle through a and b.
double distance_to_geodesic(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 n = a.cross(b).normalized();
  return std::abs(std::asin(std::clamp(n.dot(p), -1.0, 1.0)));
}

struct ConditionedMean {
  double t = 0;
  std::optional<Vec3> mean;  // none if the loop failed (non-finite step)
  ConvergenceReport report;
  std::string error;
};

std::vector<ConditionedMean> condition_over(const Gaussian<TimeSphere>& joint,
                                            const std::vector<double>& times, bool transport) {
  ConditionOptions options;
  options.parallel_transport = transport;
  options.gauss_newton.throw_if_not_converged = transport;  // without: reported, not hidden
  const Conditioner<TimeSphere, 0> conditioner(joint, options);
  std::vector<ConditionedMean> out;
  for (double t : times) {
    ConditionedMean c;
    c.t = t;
    try {
      const Estimate<S2> e = conditioner(Eigen::Matrix<double, 1, 1>(t));
      c.mean = e.gaussian.mean();
      c.report = e.report;
    } catch (const ConvergenceError& error) {
      if (transport) throw;
      c.error = error.what();
    }
    out.push_back(std::move(c));
  }
  return out;
}

// The means that exist, their largest distance to the geodesic through the outer two, and the
// JSON of the whole series.
struct Series {
  std::vector<Vec3> means;
  double max_distance = 0;
  json::Value numbers;
};

Series summarise(const std::vector<ConditionedMean>& list) {
  Series s;
  for (const ConditionedMean& c : list)
    if (c.mean) s.means.push_back(*c.mean);
  json::Value entries;
  for (const ConditionedMean& c : list) {
    json::Value e;
    e.set("t", c.t);
    if (c.mean) {
      e.set("mean", to_json(*c.mean));
      e.set("report", to_json(c.report));
      if (s.means.size() >= 2)
        e.set("distance_to_geodesic",
              distance_to_geodesic(*c.mean, s.means.front(), s.means.back()));
    } else {
      e.set("error", c.error);
    }
    entries.push_back(std::move(e));
  }
  if (s.means.size() >= 2)
    for (const Vec3& m : s.means)
      s.max_distance = std::max(s.max_distance, distance_to_geodesic(m, s.means.front(), s.means.back()));
  s.numbers.set("means", std::move(entries));
  s.numbers.set("max_distance_to_geodesic_through_outer_means", s.max_distance);
  int converged = 0;
  for (const ConditionedMean& c : list) converged += c.mean && c.report.converged;
  s.numbers.set("converged_count", converged);
  s.numbers.set("count", static_cast<int>(list.size()));
  return s;
}

std::vector<Eigen::Vector3f> through(const std::vector<Vec3>& points) {
  std::vector<Eigen::Vector3f> line;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const std::vector<Eigen::Vector3f> arc = geodesic_arc(points[i], points[i + 1], 8);
    line.insert(line.end(), arc.begin() + (i ? 1 : 0), arc.end());
  }
  return line;
}

}  // namespace

std::unique_ptr<FigureParameters> read_fig9(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<JointConditioningParameters>();
  out->header = read_header(config);
  const json::Value& j = p["joint"];
  out->t = j["mean"]["t"].number();
  out->x = read_sphere_point(j["mean"]["x"]);
  out->covariance = scenes::read_covariance(j["covariance"], 3);
  static_cast<void>(out->joint());  // its errors, before t_range's
  const std::vector<double> range = p["t_range"].numbers(2);
  out->steps = read_integer_in(p["steps"], 3, 200);
  if (!(range[1] > range[0]))
    throw json::TypeError(p["t_range"].path() + ": expected [t_min, t_max] with t_min < t_max");
  out->t_min = range[0];
  out->t_max = range[1];
  return out;
}

Figure JointConditioningParameters::build() const {
  const Gaussian<TimeSphere> joint = this->joint();
  std::vector<double> times;
  for (int i = 0; i < steps; ++i) times.push_back(t_min + (t_max - t_min) * i / (steps - 1));

  const Gaussian<S2> marginal_x = marginal<1>(joint);
  const std::vector<ConditionedMean> with = condition_over(joint, times, true);
  const std::vector<ConditionedMean> without = condition_over(joint, times, false);
  Series yellow = summarise(with), blue = summarise(without);

  std::vector<Vec3> focus{marginal_x.mean()};
  focus.insert(focus.end(), yellow.means.begin(), yellow.means.end());
  focus.insert(focus.end(), blue.means.begin(), blue.means.end());
  render::Scene scene =
      make_panel(header, figure_title(header, "conditioning N(x | t), x ∈ S², t ∈ ℝ, with and without transport"), focus);
  scene.sphere.color = render::rgba(0.93f, 0.93f, 0.95f, 1.0f);
  for (double k : {1.0, 2.0})
    scene.polylines.push_back(polyline(sphere_ellipse(marginal_x, k), palette::gray,
                                       k == 1.0 ? 5.0f : 3.0f, false, true));
  scene.markers.push_back(marker(marginal_x.mean(), palette::gray, 14.0f));
  scene.labels.push_back(label("N(x)", marginal_x.mean(), style::kLabelSize, palette::dark_gray));
  if (blue.means.size() >= 2)
    scene.polylines.push_back(polyline(geodesic_arc(blue.means.front(), blue.means.back(), 128),
                                       palette::blue, 3.0f, true));
  scene.polylines.push_back(polyline(through(blue.means), palette::blue, 4.0f));
  scene.polylines.push_back(polyline(through(yellow.means), palette::yellow, 6.0f));
  for (const Vec3& m : blue.means) scene.markers.push_back(marker(m, palette::blue, 13.0f));
  for (const Vec3& m : yellow.means) scene.markers.push_back(marker(m, palette::yellow, 13.0f));
  // Each series named in its own colour (the yellow outlined to read on the light sphere), the
  // yellow at its first mean, where the sphere has room beside it, the blue at its last.
  if (!yellow.means.empty()) {
    scene.labels.push_back(label("with transport, Λ∥", yellow.means.front(), style::kLabelSize, palette::yellow));
    scene.labels.back().halo = style::kYellowOutline;
  }
  if (!blue.means.empty())
    scene.labels.push_back(label("without transport, Λ", blue.means.back(), style::kLabelSize, palette::blue));
  style::add_notes(scene, {"gray: the marginal N(x), 1 and 2 σ; yellow: the means with transport, on one geodesic; "
                           "blue: without; dashed blue: the geodesic through the outer blue means"});

  // The closed form with transport and a Euclidean input, Exp_muO(Sigma_OI Sigma_II^-1 (t - mu_t)) (Sec. V).
  const Eigen::Matrix3d& sigma = joint.covariance();
  const Eigen::Vector2d slope = sigma.block<2, 1>(1, 0) / sigma(0, 0);
  double closed_form_error = 0;
  for (const ConditionedMean& c : with) {
    const Vec3 expected = S2::exp(marginal_x.mean(), slope * (c.t - joint.mean()[0]));
    closed_form_error = std::max(closed_form_error, S2::distance(expected, *c.mean));
  }

  Figure fig = make_figure(header, std::move(scene),
                           "Conditioning N(x | t), x on S^2, t in R, with (yellow) and without "
                           "(blue) parallel transport; marginal N(x) in gray.");
  fig.numbers.set("joint", to_json(joint));
  fig.numbers.set("marginal_x", to_json(marginal_x));
  fig.numbers.set("t", to_json(Eigen::Map<const Eigen::VectorXd>(times.data(), steps)));
  yellow.numbers.set("max_distance_to_closed_form", closed_form_error);
  fig.numbers.set("with_transport", std::move(yellow.numbers));
  fig.numbers.set("without_transport", std::move(blue.numbers));
  std::vector<ConvergenceReport> with_reports, without_reports;
  for (const ConditionedMean& c : with) with_reports.push_back(c.report);
  for (const ConditionedMean& c : without)
    if (c.mean) without_reports.push_back(c.report);
  record_convergence(fig, "conditioning", "N(x | t) with transport (Λ∥), at every t", with_reports,
                     "with transport and a Euclidean input the first step reaches the closed form and the second "
                     "confirms it; at t = μ_t the first step is already 0: 1 iteration");
  record_convergence(fig, "conditioning", "N(x | t) without transport (Λ, previous work), at every t",
                     without_reports,
                     "without transport the fixed point is not the closed form and the loop converges linearly, the "
                     "slower the further t is from μ_t (it can fail to converge)");
  fig.framing = {{0}};
  return fig;
}

}  // namespace riemlab::figures
