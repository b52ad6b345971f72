#include "app/gui/difference_panel.hpp"

#include <algorithm>
#include <cmath>

#include "scenes/figures/sphere_drawing.hpp"

namespace riemlab::gui {
namespace {

// The largest |value| of the field on 4000 Fibonacci points of the sphere (at least 1e-6).
float largest_magnitude(const render::SphereField& field) {
  float largest = 1e-6f;
  for (const Eigen::Vector3d& p : figures::fibonacci_sphere(4000)) {
    const Eigen::Vector3f x = p.cast<float>();
    float d = 0.0f;
    for (const render::FieldTerm& t : field.terms) {
      const Eigen::Vector3f y = t.rotation.transpose() * x;
      const float s = std::hypot(y.x(), y.y());
      const float angle = std::atan2(s, y.z());
      const Eigen::Vector2f dir =
          s > 1e-20f ? Eigen::Vector2f(y.x() / s, y.y() / s) : Eigen::Vector2f(1, 0);
      d += t.constant - 0.5f * angle * angle * dir.dot(t.precision * dir);
    }
    if (std::isfinite(d)) largest = std::max(largest, std::abs(d));
  }
  return largest;
}

}  // namespace

bool has_difference(const figures::Figure& figure) {
  if (figure.panels.size() < 2) return false;
  const auto& a = figure.panels[0].sphere.heatmap;
  const auto& b = figure.panels[1].sphere.heatmap;
  return a && b && a->field.combine == render::FieldCombine::sum &&
         b->field.combine == render::FieldCombine::sum &&
         a->field.terms.size() + b->field.terms.size() <=
             static_cast<std::size_t>(render::kMaxFieldTerms);
}

// Each right-hand term c - 1/2 u^T P u enters as -c + 1/2 u^T P u: a term of the same form with
// constant -c and precision -P.
render::Scene difference_panel(const figures::Figure& figure) {
  render::Scene scene = figure.panels[1];
  render::Heatmap& h = *scene.sphere.heatmap;
  h.field = figure.panels[0].sphere.heatmap->field;
  for (render::FieldTerm t : figure.panels[1].sphere.heatmap->field.terms) {
    t.constant = -t.constant;
    t.precision = -t.precision;
    h.field.terms.push_back(t);
  }
  const float largest = largest_magnitude(h.field);
  h.low = -largest;
  h.high = largest;
  h.colorbar = true;
  h.colorbar_label = "true - approximation";
  for (render::Label& l : scene.labels) {
    if (!l.anchor_world) {
      l.text = "difference: true - approximation";
      break;
    }
  }
  return scene;
}

}  // namespace riemlab::gui
