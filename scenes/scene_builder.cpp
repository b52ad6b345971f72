// What the scene file's primitives share (scene_builder.hpp): the Gaussians defined so far, found
// by name, points given as coordinates or as a Gaussian's name, the count of line points against
// its limit, and covariances read with the scene file's errors.
#include "scenes/scene_builder.hpp"

#include <string>

namespace riemlab::scenes::detail {

Eigen::MatrixXd scene_covariance(const json::Value& v, int d, std::string_view what) {
  try {
    return read_covariance(v, d, what);
  } catch (const riemlab::Error& e) {
    throw SceneFileError(e.what());
  }
}

const Gaussian<Sphere2>& SceneBuilder::named(const json::Value& name) {
  const std::string n = name.string();
  const auto it = out_.gaussians.find(n);
  if (it == out_.gaussians.end()) fail(name, "no Gaussian named '" + n + "' is defined above");
  return it->second;
}

Eigen::Vector3d SceneBuilder::sphere_point(const json::Value& v) {
  if (v.is_string()) return named(v).mean();
  return read_unit_vector(v);
}

Eigen::Vector3d SceneBuilder::any_point(const json::Value& v) {
  if (v.is_string()) return named(v).mean();
  return read_position(v);
}

void SceneBuilder::count_line_points(const json::Value& at, long long n) {
  line_points_ += n;
  if (line_points_ > render::kMaxLinePoints) {
    fail(at, "the scene's lines reach " + std::to_string(line_points_) + " points, at most " +
                 std::to_string(render::kMaxLinePoints) + " over all polylines, geodesics and contours");
  }
}

}  // namespace riemlab::scenes::detail
