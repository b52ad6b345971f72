// What the explorer can edit in a figure's parameters (the "parameters" of its scene file,
// assets/figures/NAME.json), found by shape: every {"mean": [x, y, z], "covariance": 2 x 2} is a
// Gaussian on S^2 (its mean, and its ellipse on the tangent plane), 3-vectors named initial, g, h,
// b, point, start, x, new_start, new_end or starts[i] are points of S^2, booleans are switches,
// and numbers directly under "parameters" are editable scalars.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "app/gui/json_path.hpp"
#include "engine/io/json.hpp"

namespace riemlab::gui {

struct GaussianSpec {
  JsonPath mean, covariance;
};

struct FigureParameters {
  std::vector<GaussianSpec> gaussians;
  std::vector<JsonPath> points;    // other points of S^2
  std::vector<JsonPath> switches;  // booleans
  std::vector<JsonPath> scalars;   // plain numbers directly under "parameters"
};

// Walks config["parameters"] depth first (nothing if it has none).
FigureParameters find_parameters(const json::Value& config);

// The point of S^2 at `path` (any non-zero 3-vector, normalised: figures::read_sphere_point).
Eigen::Vector3d point_at(const json::Value& config, const JsonPath& path);
// Writes x / |x|, rounded to 1e-6 (what a user would type; the figure reads it back normalised).
void set_point(json::Value& config, const JsonPath& path, const Eigen::Vector3d& x);

// The 2 x 2 matrix at `path` (find_parameters checked its shape).
Eigen::Matrix2d matrix_at(const json::Value& config, const JsonPath& path);
// Writes m rounded to 1e-12 (a clamped standard deviation of 1e-3 has a variance of 1e-6).
void set_matrix(json::Value& config, const JsonPath& path, const Eigen::Matrix2d& m);

}  // namespace riemlab::gui
