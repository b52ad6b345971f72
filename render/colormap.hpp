// Colour maps for scalar fields: the paper's blue-to-red map (MATLAB "jet"-like: low blue, high
// red) and a perceptually uniform one (a 9-stop piecewise-linear fit of viridis). The same maps
// are written in GLSL in shaders/colormap.glsl; tests hold the two together.
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace riemlab::render {

enum class Colormap { paper, viridis };

// Colour at t in [0, 1] (clamped), RGB in [0, 1].
Eigen::Vector3f colormap(Colormap map, float t);

std::string_view colormap_name(Colormap map);  // "paper", "viridis"

}  // namespace riemlab::render
