#include "app/gui/display_settings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "app/gui/contours.hpp"

namespace riemlab::gui {

float field_value(const render::SphereField& field, const Eigen::Vector3f& x) {
  const auto term = [&](const render::FieldTerm& t) {
    const Eigen::Vector3f y = t.rotation.transpose() * x;
    const float s = std::hypot(y.x(), y.y());
    const float angle = std::atan2(s, y.z());  // |Log_e(y)|
    const Eigen::Vector2f dir = s > 1e-20f ? Eigen::Vector2f(y.x() / s, y.y() / s)
                                           : Eigen::Vector2f(1.0f, 0.0f);
    return t.constant - 0.5f * angle * angle * dir.dot(t.precision * dir);
  };
  if (field.combine == render::FieldCombine::sum) {
    float sum = 0.0f;
    for (const render::FieldTerm& t : field.terms) sum += term(t);
    return sum;
  }
  std::vector<float> values;
  float top = -std::numeric_limits<float>::infinity();
  for (const render::FieldTerm& t : field.terms) {
    values.push_back(term(t));
    top = std::max(top, values.back());
  }
  float sum = 0.0f;
  for (float v : values) sum += std::exp(v - top);
  return top + std::log(sum);
}

render::Scene apply_display_settings(render::Scene scene, const DisplaySettings& settings) {
  if (!settings.tangent_planes) scene.tangent_planes.clear();
  if (!settings.frames) scene.frames.clear();
  if (scene.sphere.heatmap) {
    render::Heatmap& heatmap = *scene.sphere.heatmap;
    if (settings.colormap) heatmap.colormap = *settings.colormap;
    if (!settings.auto_range && settings.high > settings.low) {
      heatmap.low = settings.low;
      heatmap.high = settings.high;
    }
    if (settings.contour_levels > 0 && !heatmap.field.terms.empty()) {
      const std::vector<float> levels = evenly_spaced_levels(heatmap.low, heatmap.high,
                                                             settings.contour_levels);
      for (std::vector<Eigen::Vector3f>& line :
           sphere_contours([&](const Eigen::Vector3f& x) { return field_value(heatmap.field, x); },
                           levels)) {
        render::Polyline p;
        p.points = std::move(line);
        p.color = render::rgba(0.1f, 0.1f, 0.1f, 0.85f);
        p.width = 1.2f;
        scene.polylines.push_back(std::move(p));
      }
    }
  }
  return scene;
}

}  // namespace riemlab::gui
