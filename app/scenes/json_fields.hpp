// Strict readers for the scene file's JSON: unknown member names are errors, and every error
// names the member by its path ("gaussians[1].covariance") and says what was expected.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::scenes {

// A scene file that cannot be drawn. what() is "<file>: <path>: <problem>".
struct SceneFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws SceneFileError("<path>: <message>").
[[noreturn]] void fail(const json::Value& at, const std::string& message);

// `object` must be a JSON object whose member names are all in `allowed`.
void check_members(const json::Value& object, std::initializer_list<std::string_view> allowed);

Eigen::Vector3d read_vec3(const json::Value& v);
Eigen::Vector2d read_vec2(const json::Value& v);
// A point of S^2: three numbers of norm 1 (within 1e-6); returned normalised exactly.
Eigen::Vector3d read_unit_vector(const json::Value& v);
template <int N>
Eigen::Matrix<double, N, N> read_square(const json::Value& v);
// [r, g, b], [r, g, b, a] with entries in [0, 1], or "#rrggbb" / "#rrggbbaa".
render::Color read_color(const json::Value& v);
double read_positive(const json::Value& v);
// One of `choices`; returns its index.
int read_choice(const json::Value& v, std::initializer_list<std::string_view> choices);

}  // namespace riemlab::scenes
