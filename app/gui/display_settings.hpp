// What every scene can be asked to show differently, whatever built it: the heatmap's colour map
// and range, contour lines of the field, and whether tangent planes and frames are drawn. Applied
// to a built scene, so the builders stay pure.
#pragma once

#include <optional>

#include "render/scene.hpp"

namespace riemlab::gui {

struct DisplaySettings {
  std::optional<render::Colormap> colormap;  // unset: the scene's own
  bool auto_range = true;                    // the builder's range
  float low = -10.0f, high = 0.0f;           // used when !auto_range
  int contour_levels = 0;                    // 0: none; else evenly spaced in the range
  bool tangent_planes = true;
  bool frames = true;
};

// The scene as shown: `scene` with the settings applied (contours as the heatmap's own lines).
render::Scene apply_display_settings(render::Scene scene, const DisplaySettings& settings);

// The field's value at a point of the sphere (the same formula as shaders/sphere.frag).
float field_value(const render::SphereField& field, const Eigen::Vector3f& x);

}  // namespace riemlab::gui
