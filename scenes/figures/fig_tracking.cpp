// s2_tracking, beyond the paper (docs/control.md): tracking control on S^2. Demonstrations on
// R x S^2 (time, point) are fitted by a GMM (EM from a time-based initialisation, Sec. III-C);
// its GMR N(x | t) over time (eqs. 19-25) is the reference; the batch LQR of
// engine/control/tracking.hpp follows it from a start point at rest (dragged in the explorer),
// once with each precision transported from its mean to the state where it is used (yellow) and
// once with Sigma_t^-1 taken as it is in the state's tangent space (blue).
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/control/tracking.hpp"
#include "engine/mixture/em.hpp"
#include "engine/mixture/gmr.hpp"
#include "engine/mixture/time_based_init.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kDegree = M_PI / 180.0;
// The demonstrations' path: azimuth and elevation move linearly from their first to their last
// value over t in [0, 1], the elevation bowed by bend * sin(pi t); each demonstration draws its
// five numbers with a normal spread of `noise` degrees.
struct Path {
  double azimuth[2], elevation[2], bend;
};

Vec3 on_path(const Path& p, double t) {
  const double az = (p.azimuth[0] + (p.azimuth[1] - p.azimuth[0]) * t) * kDegree;
  const double el =
      (p.elevation[0] + (p.elevation[1] - p.elevation[0]) * t + p.bend * std::sin(M_PI * t)) * kDegree;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

struct Demonstrations {
  Eigen::MatrixXd points;               // 4 x (count * samples): (t, x) of R1xS2
  std::vector<std::vector<Vec3>> curves;  // per demonstration, its points of S^2
};

Demonstrations demonstrate(const json::Value& j) {
  Path path{};
  const std::vector<double> az = j["azimuth_deg"].numbers(2), el = j["elevation_deg"].numbers(2);
  path = {{az[0], az[1]}, {el[0], el[1]}, read_number_in(j["bend_deg"], -90.0, 90.0)};
  for (double e : el)
    if (std::abs(e) > 80.0)
      throw json::TypeError(j["elevation_deg"].path() + ": elevations within ±80° (got " +
                            style::number(e, 1) + ")");
  const int count = read_integer_in(j["count"], 1, 50);
  const int samples = read_integer_in(j["samples"], 5, 400);
  const double noise = read_number_in(j["noise_deg"], 0.0, 20.0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(read_integer_in(j["seed"], 0, 1'000'000)));
  std::normal_distribution<double> normal(0.0, noise);
  Demonstrations d;
  d.points.resize(4, count * samples);
  for (int k = 0; k < count; ++k) {
    Path p = path;
    for (double* v : {&p.azimuth[0], &p.azimuth[1], &p.elevation[0], &p.elevation[1], &p.bend})
      *v += normal(rng);
    d.curves.emplace_back();
    for (int i = 0; i < samples; ++i) {
      const double t = static_cast<double>(i) / (samples - 1);
      const Vec3 x = on_path(p, t);
      d.points.col(k * samples + i) << t, x;
      d.curves.back().push_back(x);
    }
  }
  return d;
}

// GMR's N(x | t) at `steps` times in [0, 1], as the tracking reference.
TrackingReference regress(const Gmm<Manifold>& gmm, int steps,
                          std::vector<ConvergenceReport>& reports) {
  const int input[] = {0};
  const Gmr<Manifold> gmr(gmm, input);
  TrackingReference r;
  for (int i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) / (steps - 1);
    GmrResult<Manifold> g = gmr(Eigen::Matrix<double, 1, 1>(t));
    r.means.push_back(g.gaussian.mean());
    r.covariances.push_back(g.gaussian.covariance());
    reports.push_back(g.mean_report);
  }
  return r;
}

Gaussian<S2> sphere_gaussian(const TrackingReference& r, std::size_t i) {
  return Gaussian<S2>(Vec3(r.means[i]), Eigen::Matrix2d(r.covariances[i]));
}

std::vector<Eigen::Vector3f> curve_of(const Eigen::MatrixXd& columns) {
  std::vector<Eigen::Vector3f> out;
  for (Eigen::Index i = 0; i < columns.cols(); ++i) out.push_back(to_float(columns.col(i)));
  return out;
}

std::vector<Eigen::Vector3f> curve_of(const std::vector<Eigen::VectorXd>& points) {
  std::vector<Eigen::Vector3f> out;
  for (const Eigen::VectorXd& x : points) out.push_back(to_float(x));
  return out;
}

// What the picture claims of a trajectory: on the sphere, from the start, near the tight means.
json::Value describe(const TrackingResult& result, const TrackingReference& r) {
  const Manifold& s2 = Manifold::sphere2();
  double off_sphere = 0.0, worst_sigma = 0.0;
  json::Value::Array distance, sigmas;
  for (Eigen::Index t = 0; t < result.states.cols(); ++t) {
    off_sphere = std::max(off_sphere, std::abs(result.states.col(t).norm() - 1.0));
    const Eigen::VectorXd e = s2.log(r.means[t], result.states.col(t));
    const double mahalanobis = std::sqrt(e.dot(r.covariances[t].ldlt().solve(e)));
    distance.emplace_back(e.norm());
    sigmas.emplace_back(mahalanobis);
    if (t >= result.states.cols() / 4) worst_sigma = std::max(worst_sigma, mahalanobis);
  }
  json::Value out;
  out.set("states", to_json(Eigen::MatrixXd(result.states.transpose())));
  out.set("distance_to_reference_mean", json::Value(std::move(distance)));
  out.set("mahalanobis_to_reference", json::Value(std::move(sigmas)));
  out.set("max_mahalanobis_after_first_quarter", worst_sigma);
  out.set("max_off_unit_norm", off_sphere);
  out.set("cost", result.cost);
  out.set("report", to_json(result.report));
  return out;
}

struct Tracked {
  TrackingResult with, without;
};

Tracked track_both(const TrackingReference& r, const Vec3& start, double dt, double control_cost) {
  TrackingOptions o;
  o.dt = dt;
  o.control_cost = control_cost;
  Tracked out;
  out.with = track(Manifold::sphere2(), start, r, o);
  o.transport_precisions = false;
  o.gauss_newton.throw_if_not_converged = false;  // without transport: reported, not hidden
  out.without = track(Manifold::sphere2(), start, r, o);
  return out;
}

void draw(render::Scene& scene, const Demonstrations& demos, const TrackingReference& r,
          const Tracked& tracked, const Vec3& start, int tube_every) {
  scene.sphere.color = render::rgba(0.93f, 0.93f, 0.95f, 1.0f);
  for (const std::vector<Vec3>& c : demos.curves) {
    std::vector<Eigen::Vector3f> line;
    for (const Vec3& x : c) line.push_back(to_float(x));
    scene.polylines.push_back(polyline(std::move(line), palette::light_gray, 2.0f));
  }
  for (std::size_t i = 0; i < r.means.size(); i += static_cast<std::size_t>(tube_every))
    scene.polylines.push_back(polyline(sphere_ellipse(sphere_gaussian(r, i)), palette::gray,
                                       2.5f, false, true));
  scene.polylines.push_back(polyline(curve_of(r.means), palette::dark_gray, 3.0f, true));
  scene.polylines.push_back(polyline(curve_of(tracked.without.states), palette::blue, 5.0f));
  scene.polylines.push_back(polyline(curve_of(tracked.with.states), palette::yellow, 6.0f));
  scene.markers.push_back(marker(start, palette::black, 16.0f));
  scene.markers.push_back(marker(Vec3(r.means.back()), palette::dark_gray, 12.0f));
  scene.labels.push_back(label("start x₀", start, style::kLabelSize, palette::black));
  scene.labels.push_back(
      label("GMR μ(t)", Vec3(r.means[r.means.size() / 2]), style::kLabelSize, palette::dark_gray));
  const Eigen::Index mid = tracked.with.states.cols() / 3;
  scene.labels.push_back(label("with transport", Vec3(tracked.with.states.col(mid)),
                               style::kLabelSize, palette::yellow));
  scene.labels.back().halo = style::kYellowOutline;
  scene.labels.push_back(label("without", Vec3(tracked.without.states.col(mid / 2)),
                               style::kLabelSize, palette::blue));
}

// GMR's reference and the report of each of its steps.
struct TrackingGmrReference {
  TrackingReference r;
  std::vector<ConvergenceReport> reports;
};

// s2_tracking: {"demonstrations": {"azimuth_deg", "elevation_deg": [2], "bend_deg", "count",
// "samples", "noise_deg", "seed"}, "components": 1-12, "steps": 3-400, "start": point,
// "dt": 1e-4-1, "control_cost": 1e-12-1e6}. The demonstrations, the GMM and GMR's reference
// depend on the file alone: computed when it is read, shared by clones (a drag of the start
// tracks again, no more).
struct S2TrackingParameters final : FigureParametersOf<S2TrackingParameters> {
  FigureHeader header;
  std::shared_ptr<const Demonstrations> demonstrations;
  int components = 1;
  std::shared_ptr<const EmFit<Manifold>> em;
  int steps = 3;
  std::shared_ptr<const TrackingGmrReference> reference;
  Vec3 start;
  double dt = 0.01, control_cost = 0.01;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.point(parameter_path("start"), start);
    v.scalar(parameter_path("components"), components);
    v.scalar(parameter_path("steps"), steps);
    v.scalar(parameter_path("dt"), dt);
    v.scalar(parameter_path("control_cost"), control_cost);
  }
};

}  // namespace

std::unique_ptr<FigureParameters> read_s2_tracking(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<S2TrackingParameters>();
  out->header = read_header(config);
  out->demonstrations = std::make_shared<const Demonstrations>(demonstrate(p["demonstrations"]));
  const Eigen::MatrixXd& points = out->demonstrations->points;
  const Manifold& m = Manifold::parse("R1xS2");
  out->components = read_integer_in(p["components"], 1, 12);
  EmOptions em_options;
  em_options.max_steps = 500;  // these curve-like data take over 100 steps to converge
  out->em = std::make_shared<const EmFit<Manifold>>(
      fit_em(points, init_time_based(m, points, 0, out->components), em_options));
  out->steps = read_integer_in(p["steps"], 3, 400);
  auto reference = std::make_shared<TrackingGmrReference>();
  reference->r = regress(out->em->gmm, out->steps, reference->reports);
  out->reference = std::move(reference);
  out->start = read_sphere_point(p["start"]);
  out->dt = read_number_in(p["dt"], 1e-4, 1.0);
  out->control_cost = read_number_in(p["control_cost"], 1e-12, 1e6);
  return out;
}

Figure S2TrackingParameters::build() const {
  const Demonstrations& demos = *demonstrations;
  const EmFit<Manifold>& fit = *em;
  const TrackingReference& r = reference->r;
  const std::vector<ConvergenceReport>& gmr_reports = reference->reports;
  const Tracked tracked = track_both(r, start, dt, control_cost);

  std::vector<Vec3> focus{start};
  for (const Eigen::VectorXd& x : r.means) focus.push_back(x);
  render::Scene scene = make_panel(
      header, figure_title(header, "tracking GMR's N(x | t) on S² by a batch LQR"), focus);
  const int tube_every = std::max(1, steps / 12);
  draw(scene, demos, r, tracked, start, tube_every);
  style::add_notes(scene, {"light gray: the demonstrations; gray: GMR N(x | t) (" + style::eqs(19, 25) +
                           ") of a GMM fitted to them, its mean dashed and 1 σ along it; yellow: the "
                           "LQR trajectory from x₀ at rest with each precision transported from its "
                           "mean to the state; blue: the same without transport (docs/control.md)",
                           "near the south pole the tangent bases turn quickly from point to point: "
                           "a precision used where it was not computed pulls the wrong way"});

  Figure fig = make_figure(header, std::move(scene),
                           "Beyond the paper: a batch LQR on S^2 tracking GMR's N(x | t), with "
                           "(yellow) and without (blue) transported precisions.");
  json::Value em;
  em.set("steps", fit.report.steps);
  em.set("converged", fit.report.converged());
  em.set("summary", fit.report.to_string());
  fig.numbers.set("em", std::move(em));
  json::Value reference;
  for (std::size_t i = 0; i < r.means.size(); ++i) reference.push_back(to_json(sphere_gaussian(r, i)));
  fig.numbers.set("reference", std::move(reference));
  fig.numbers.set("start", to_json(start));
  fig.numbers.set("with_transport", describe(tracked.with, r));
  fig.numbers.set("without_transport", describe(tracked.without, r));
  ConvergenceRecord em_record{"EM", "EM of the GMM of the demonstrations (M steps)", {fit.report.steps},
                              {}, fit.report.converged() ? 1 : 0,
                              "EM steps are not Gauss-Newton iterations (see fig5a's row)"};
  fig.convergence.push_back(std::move(em_record));
  record_convergence(fig, "GMR", "N(x | t) at every step of the reference", gmr_reports);
  record_convergence(fig, "LQR", "the tracking trajectory, re-linearised", {tracked.with.report},
                     "with transported precisions");
  record_convergence(fig, "LQR", "the tracking trajectory without transport", {tracked.without.report},
                     "without transport the linearisation is inexact: more iterations");
  fig.framing = {{0}};
  return fig;
}

}  // namespace riemlab::figures
