#include "app/gui/teaching.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/manifold/sphere2.hpp"

namespace riemlab::gui {

TeachingStepper::TeachingStepper(std::string operation, Eigen::Vector3d initial,
                                 std::function<Eigen::Vector3d(const Eigen::Vector3d&)> one_iteration)
    : operation_(std::move(operation)),
      initial_(initial.normalized()),
      estimate_(initial_),
      one_iteration_(std::move(one_iteration)) {}

const TeachingStep& TeachingStepper::step() {
  const Eigen::Vector3d next = one_iteration_(estimate_);
  TeachingStep s;
  s.from = estimate_;
  s.to = next;
  // Exp_from(Delta) = next, so Delta = Log_from(next) (|Delta| < pi in every Gauss-Newton step
  // that lands on the sphere's other side short of the antipode).
  s.delta = S2::log(s.from, s.to);
  s.norm = s.delta.norm();
  estimate_ = next;
  steps_.push_back(s);
  return steps_.back();
}

void TeachingStepper::restart() {
  estimate_ = initial_;
  steps_.clear();
}

void draw_teaching_steps(const TeachingStepper& stepper, render::Scene& scene) {
  const render::Color delta_color = render::rgba(0.95f, 0.55f, 0.05f);
  const render::Color path_color = render::rgba(0.1f, 0.1f, 0.1f);
  const std::vector<TeachingStep>& steps = stepper.steps();
  // Every estimate gets a marker; the start and the current estimate a label.
  const auto draw_estimate = [&](const Eigen::Vector3d& p, int index) {
    render::Marker m;
    m.position = p.cast<float>();
    m.color = render::rgba(1.0f, 1.0f, 1.0f);
    m.outline = render::rgba(0.0f, 0.0f, 0.0f);
    m.size = 11.0f;
    scene.markers.push_back(m);
    if (index != 0 && index != static_cast<int>(steps.size())) return;
    render::Label label;
    label.text = index == 0 ? "start" : "after " + std::to_string(index) + " steps";
    label.anchor_world = p.cast<float>();
    label.size = 18.0f;
    label.color = render::rgba(0.5f, 0.25f, 0.0f);
    scene.labels.push_back(label);
  };
  draw_estimate(steps.empty() ? stepper.estimate() : steps.front().from, 0);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const TeachingStep& s = steps[i];
    const S2::Basis basis = S2::tangent_basis(s.from);
    if (i + 1 == steps.size()) {
      render::TangentPlane plane;
      plane.center = s.from.cast<float>();
      plane.basis = basis.cast<float>();
      plane.half_size = static_cast<float>(std::max(0.25, 1.3 * s.norm));
      plane.fill = render::rgba(0.95f, 0.8f, 0.4f, 0.3f);
      scene.tangent_planes.push_back(plane);
    }
    // Delta on the tangent plane at the estimate: an arrow from mu along B Delta.
    const Eigen::Vector3d tip = s.from + basis * s.delta;
    render::Polyline arrow;
    arrow.points = {s.from.cast<float>(), tip.cast<float>()};
    arrow.color = delta_color;
    arrow.width = 3.0f;
    scene.polylines.push_back(arrow);
    if (s.norm > 1e-9) {
      const Eigen::Vector3d along = (tip - s.from).normalized();
      const Eigen::Vector3d side = s.from.cross(along).normalized();
      const double head = std::min(0.05, 0.4 * s.norm);
      render::Polyline barbs;
      barbs.points = {(tip - head * along + 0.5 * head * side).cast<float>(), tip.cast<float>(),
                      (tip - head * along - 0.5 * head * side).cast<float>()};
      barbs.color = delta_color;
      barbs.width = 3.0f;
      scene.polylines.push_back(barbs);
    }
    // The geodesic Exp_from(s Delta), s in [0, 1], to the new estimate.
    render::Polyline geodesic;
    constexpr int kSamples = 32;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = static_cast<double>(k) / kSamples;
      geodesic.points.push_back(S2::exp(s.from, t * s.delta).cast<float>());
    }
    geodesic.color = path_color;
    geodesic.width = 2.0f;
    geodesic.dashed = true;
    scene.polylines.push_back(geodesic);
    draw_estimate(s.to, static_cast<int>(i) + 1);
  }
}

}  // namespace riemlab::gui
