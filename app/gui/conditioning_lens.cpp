#include "app/gui/conditioning_lens.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/sphere_drawing.hpp"

namespace riemlab::gui {
namespace {

ConditionOptions options(bool transport, int max_iterations) {
  ConditionOptions o;
  o.parallel_transport = transport;
  o.gauss_newton.max_iterations = max_iterations;
  o.gauss_newton.throw_if_not_converged = false;  // without transport it may not converge: shown
  return o;
}

Eigen::Matrix<double, 1, 1> input(double t) { return Eigen::Matrix<double, 1, 1>(t); }

}  // namespace

ConditioningLens::ConditioningLens(Gaussian<TimeSphere> joint, double t_min, double t_max, int steps,
                                   bool transport, double t)
    : joint_(std::move(joint)), parallel_transport_(transport), t_(std::clamp(t, t_min, t_max)),
      t_min_(t_min), t_max_(t_max) {
  steps = std::clamp(steps, 3, 200);
  for (int i = 0; i < steps; ++i) curve_.push_back(condition_at(t_min + (t_max - t_min) * i / (steps - 1)));
  at_t_ = condition_at(t_);
  if (at_t_.mean) {
    try {
      conditional_ = Conditioner<TimeSphere, 0>(joint_, options(parallel_transport_, 100))(input(t_)).gaussian;
    } catch (const Error&) {
      conditional_.reset();
    }
  }
}

ConditioningLens::Point ConditioningLens::condition_at(double t) const {
  Point p;
  p.t = t;
  try {
    const Estimate<S2> e = Conditioner<TimeSphere, 0>(joint_, options(parallel_transport_, 100))(input(t));
    p.mean = e.gaussian.mean();
    p.report = e.report;
  } catch (const Error& error) {
    p.error = error.what();
  }
  return p;
}

void ConditioningLens::draw(render::Scene& scene) const {
  const render::Color orange = render::rgba(0.95f, 0.45f, 0.0f);
  render::Polyline line;
  line.color = orange;
  line.width = 3.0f;
  std::vector<Eigen::Vector3d> means;
  for (const Point& p : curve_) {
    if (p.mean) means.push_back(*p.mean);
  }
  for (std::size_t i = 0; i + 1 < means.size(); ++i) {
    const std::vector<Eigen::Vector3f> arc = figures::geodesic_arc(means[i], means[i + 1], 8);
    line.points.insert(line.points.end(), arc.begin() + (i ? 1 : 0), arc.end());
  }
  if (line.points.size() >= 2) scene.polylines.push_back(line);
  if (conditional_) {
    render::Polyline ellipse;
    ellipse.points = figures::sphere_ellipse(*conditional_, 1.0);
    ellipse.closed = true;
    ellipse.color = orange;
    ellipse.width = 3.0f;
    scene.polylines.push_back(ellipse);
  }
  if (at_t_.mean) {
    render::Marker m;
    m.position = at_t_.mean->cast<float>();
    m.color = orange;
    m.outline = render::rgba(0.0f, 0.0f, 0.0f);
    m.size = 18.0f;
    m.shape = render::MarkerShape::diamond;
    scene.markers.push_back(m);
    render::Label l;
    char text[48];
    std::snprintf(text, sizeof text, "N(x | t = %.2f)", t_);
    l.text = text;
    l.anchor_world = at_t_.mean->cast<float>();
    l.size = 24.0f;
    l.color = render::rgba(0.6f, 0.25f, 0.0f);
    scene.labels.push_back(l);
  }
}

json::Value ConditioningLens::numbers() const {
  const auto point = [](const Point& p) {
    json::Value v = json::Value::Object{};
    v.set("t", p.t);
    if (p.mean) {
      v.set("mean", figures::to_json(*p.mean));
      v.set("iterations", p.report.iterations);
      v.set("final_step", p.report.final_step);
      v.set("converged", p.report.converged);
    } else {
      v.set("error", p.error);
    }
    return v;
  };
  json::Value out = json::Value::Object{};
  out.set("parallel_transport", parallel_transport_);
  out.set("t", t_);
  json::Value at = point(at_t_);
  if (conditional_) at.set("covariance", figures::to_json(conditional_->covariance()));
  out.set("at_t", std::move(at));
  json::Value curve = json::Value::Array{};
  for (const Point& p : curve_) curve.push_back(point(p));
  out.set("curve", std::move(curve));
  return out;
}

TeachingStepper ConditioningLens::stepper() const {
  const Gaussian<TimeSphere> joint = joint_;
  const bool transport = parallel_transport_;
  const double t = t_;
  const Eigen::Vector3d start = joint.mean().tail<3>();
  return TeachingStepper(
      std::string("conditioning N(x | t) ") + (transport ? "with" : "without") +
          " transport (eqs. 16-18)",
      start, [joint, transport, t](const Eigen::Vector3d& at) {
        const Estimate<S2> e =
            Conditioner<TimeSphere, 0>(joint, options(transport, 1))(input(t), S2::Point(at));
        return Eigen::Vector3d(e.gaussian.mean());
      });
}

}  // namespace riemlab::gui
