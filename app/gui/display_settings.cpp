#include "app/gui/display_settings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>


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
    // Drawn per pixel by the renderer from the field's value (shaders/sphere.frag).
    heatmap.contour_levels = std::max(0, settings.contour_levels);
  }
  return scene;
}

}  // namespace riemlab::gui
