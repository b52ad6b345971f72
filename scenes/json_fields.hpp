// Strict readers for the scene file's JSON: unknown member names are errors, and every error
// names the member by its path ("gaussians[1].covariance") and says what was expected.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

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
void check_members(const json::Value& object, const std::vector<std::string_view>& allowed);

Eigen::Vector3d read_vec3(const json::Value& v);
Eigen::Vector2d read_vec2(const json::Value& v);
// A point of S^2: three numbers of norm 1 (within 1e-6); returned normalised exactly.
Eigen::Vector3d read_unit_vector(const json::Value& v);
template <int N>
Eigen::Matrix<double, N, N> read_square(const json::Value& v);
// [r, g, b], [r, g, b, a] with entries in [0, 1], or "#rrggbb" / "#rrggbbaa".
render::Color read_color(const json::Value& v);
double read_positive(const json::Value& v);
// A number in [low, high]; the error names both.
double read_number_in(const json::Value& v, double low, double high);
// A number in (0, high].
double read_positive_at_most(const json::Value& v, double high);
// An integer in [low, high].
int read_integer_in(const json::Value& v, int low, int high);
// [x, y, z] with every coordinate within +-render::kMaxWorldCoordinate.
Eigen::Vector3d read_position(const json::Value& v);
// [x, y] in pixels within +-render::kMaxPixelCoordinate.
Eigen::Vector2d read_pixel(const json::Value& v);
// [low, high] that can be drawn in float (render::drawable_range).
Eigen::Vector2d read_range(const json::Value& v);
// A string of at most render::kMaxTextBytes bytes.
std::string read_text(const json::Value& v);
// The elements of an array of at most `limit` of them (checked before any is read).
const json::Value::Array& read_array(const json::Value& v, long long limit);
// A rows x cols matrix written as rows; json::TypeError naming the path for another shape.
Eigen::MatrixXd read_matrix(const json::Value& v, int rows, int cols);
// The one covariance reader of scene files and figure configurations: a d x d matrix written as
// rows, symmetric positive definite (engine/gaussian/covariance.hpp) with its eigenvalues in
// [kMinVariance, kMaxVariance] (scene_limits.hpp: it is drawn in float). Throws CovarianceError
// "<path>: <what>: ..." (without "<what>: " if empty), json::TypeError for another shape.
Eigen::MatrixXd read_covariance(const json::Value& v, int d, std::string_view what = {});
// One of `choices`; returns its index.
int read_choice(const json::Value& v, std::initializer_list<std::string_view> choices);

}  // namespace riemlab::scenes
