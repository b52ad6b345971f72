// Colour maps for scalar fields: the paper's blue-to-red map (MATLAB "jet"-like: low blue, high
// red) and a perceptually uniform one (a 9-stop piecewise-linear fit of viridis). The same two
// are written in GLSL in shaders/colormap.glsl; tests hold them together. And a diverging map for
// a signed quantity (a correlation matrix, Fig. 8b): blue below the middle, white at it, red
// above, for charts' matrices only (a heatmap takes paper or viridis).
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace riemlab::render {

enum class Colormap { paper, viridis, diverging };

// Colour at t in [0, 1] (clamped), RGB in [0, 1].
Eigen::Vector3f colormap(Colormap map, float t);

std::string_view colormap_name(Colormap map);  // "paper", "viridis", "diverging"

}  // namespace riemlab::render
