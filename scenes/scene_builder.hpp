// The builder behind build_scene (scene_file.hpp), internal to the scenes library: it reads a
// scene file's members in order into a render::Scene, one family of primitives per source file:
// scene_file.cpp the document (members, counts, size, order), scene_gaussians.cpp the Gaussians,
// scene_surfaces.cpp the sphere, its heatmap and the ellipsoids, scene_curves.cpp the geodesics
// and polylines, scene_markers.cpp the points, frames and labels. scene_builder.cpp has what they
// share: the Gaussians defined so far, by name, and the count of line points.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include "scenes/json_fields.hpp"
#include "scenes/scene_file.hpp"
#include "engine/errors.hpp"
#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::scenes::detail {

// Runs `body`; an engine error (invalid mean, covariance, ...) is re-thrown with the path of the
// member it came from.
template <class F>
auto with_path(const json::Value& at, F&& body) {
  try {
    return body();
  } catch (const riemlab::Error& e) {
    if (dynamic_cast<const json::ParseError*>(&e) != nullptr) throw;
    fail(at, e.what());
  }
}

// read_covariance (json_fields.hpp) with its error as the scene file's; its message names the
// path already.
Eigen::MatrixXd scene_covariance(const json::Value& v, int d, std::string_view what);

struct GaussianLook;      // how a Gaussian is drawn (scene_gaussians.cpp)
struct TangentPlaneLook;  // its tangent plane, if drawn (scene_gaussians.cpp)

class SceneBuilder {
 public:
  SceneFile build(const json::Value& doc);

 private:
  render::Scene& scene() { return out_.scene; }

  // ---- shared by the primitives (scene_builder.cpp) ----
  const Gaussian<Sphere2>& named(const json::Value& name);
  // A point of S^2 given as [x, y, z] or as the name of a Gaussian (its mean).
  Eigen::Vector3d sphere_point(const json::Value& v);
  // A point of R^3 given as [x, y, z] or as the name of a Gaussian (its mean).
  Eigen::Vector3d any_point(const json::Value& v);
  // Points are added to polylines through here, so that a file is refused as soon as its lines
  // exceed the limit, before they are built.
  void count_line_points(const json::Value& at, long long n);

  // ---- the primitives, one member of the document's arrays each ----
  void gaussian(const json::Value& g, int index);  // scene_gaussians.cpp
  void draw_gaussian(const json::Value& g, const Gaussian<Sphere2>& gaussian, int index);
  void draw_tangent_plane(const json::Value& g, const Gaussian<Sphere2>& gaussian,
                          const GaussianLook& look, const TangentPlaneLook& plane);
  void draw_sphere_contours(const json::Value& g, const Gaussian<Sphere2>& gaussian,
                            const GaussianLook& look, bool dashed);
  void sphere(const json::Value& s);  // scene_surfaces.cpp
  void heatmap(const json::Value& h);
  void ellipsoid(const json::Value& e);
  void geodesic_arc(const json::Value& g);  // scene_curves.cpp
  void polyline(const json::Value& p);
  void point(const json::Value& p);  // scene_markers.cpp
  void frame(const json::Value& f);
  void label(const json::Value& l);

  static constexpr int kContourSamples = 96;  // points of one contour
  static constexpr int kArcSamples = 24;      // points of one arc of a geodesic polyline

  SceneFile out_;
  int gaussian_index_ = 0;
  long long line_points_ = 0;
};

}  // namespace riemlab::scenes::detail
