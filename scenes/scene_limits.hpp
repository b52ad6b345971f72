// The limits of scene files and figure configurations beyond those of what a scene may hold
// (render/scene.hpp), and the check that a built scene is within all of them. docs/scene-format.md,
// "Limits", lists every constant with its value; tests/render/test_scene_limits.cpp holds the
// document to this list.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "render/scene.hpp"

namespace riemlab::scenes {

// Gaussians defined in one scene file, and factors of one product.
inline constexpr int kMaxGaussians = 256;
// Contour levels of one Gaussian, and the largest level in standard deviations (also of an
// ellipsoid's sigma): Exp_mu of a longer tangent vector wraps around the sphere.
inline constexpr int kMaxContours = 16;
inline constexpr double kMaxContourSigma = 10.0;
// Eigenvalues of a covariance (on S^2, of an ellipsoid, in a figure's parameters): the heatmap
// draws Sigma^-1 and log |Sigma| in float, and below 1e-20 or above 1e30 they lose all meaning
// there. A very wide Gaussian is a flat field, drawn in one colour.
inline constexpr double kMinVariance = 1e-20;
inline constexpr double kMaxVariance = 1e30;
// Samples of one geodesic arc.
inline constexpr int kMinGeodesicSamples = 2, kMaxGeodesicSamples = 4096;
// The dash and the gap of a dashed polyline, in world arc length.
inline constexpr double kMinDashLength = 1e-4;
// Elements of any one array in a figure configuration's parameters (the points of fig2a, the
// starts of fig3b, ...): the builders' work grows with them.
inline constexpr int kMaxFigureListLength = 1'000;
// Splits of fig7's cross-validation, C(n, training_size): each is a fit and an evaluation.
inline constexpr int kMaxFigureSplits = 5'000;

// One named limit, for the documentation test.
struct NamedLimit {
  std::string_view name;
  double value;
};

// Every limit of render/scene.hpp and of this file, by the name the code gives it.
std::span<const NamedLimit> all_limits();

// Throws SceneFileError "<where><path>: <problem>" for the first number in `scene` that is not
// finite or beyond the limits of render/scene.hpp (a position, a width, a range in float, a count,
// a text). `where` prefixes the path, e.g. "panel 1: " for a figure's second panel.
void check_drawable(const render::Scene& scene, const std::string& where = "");

}  // namespace riemlab::scenes
