// An orbit camera: it looks at `target` from a point given by azimuth and elevation (degrees,
// world z up) at `distance`, with a perspective (vertical field of view) or orthographic
// (visible height) projection. Pixels: x to the right, y down, origin at the top-left corner of
// the viewport, pixel (i, j) covering [i, i+1) x [j, j+1) (its centre is (i + 0.5, j + 0.5)).
// JSON reading and writing lives with the scene files (scenes/camera_json.hpp), so that this
// layer does not depend on the engine.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace riemlab::render {

struct Viewport {
  int width = 1024;
  int height = 1024;
  double aspect() const { return static_cast<double>(width) / height; }
};

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
};

struct Camera {
  double azimuth_deg = 30.0;    // about world z, from the x axis
  double elevation_deg = 25.0;  // above the xy plane, in [-90, 90]
  double distance = 4.0;        // from the target to the eye, > 0
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double fov_deg = 35.0;        // vertical field of view (perspective), in (0, 180)
  bool orthographic = false;
  double ortho_height = 2.6;    // visible height in world units (orthographic)

  Eigen::Vector3d eye() const;
  // Unit vectors of the camera frame in world coordinates.
  Eigen::Vector3d forward() const;  // from the eye towards the target
  Eigen::Vector3d right() const;
  Eigen::Vector3d up() const;
  double near_plane() const;
  double far_plane() const;

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;  // GL clip space, depth in [-1, 1]
  Eigen::Matrix4d view_projection(const Viewport& viewport) const;

  // The pixel a world point lands on, or nothing if it is behind the eye.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world,
                                         const Viewport& viewport) const;
  // The ray through a pixel position (e.g. a pixel centre (i + 0.5, j + 0.5)).
  Ray unproject(const Eigen::Vector2d& pixel, const Viewport& viewport) const;
};

// A camera's frame and transform for one viewport, computed once: for projecting many points
// (label layout walks every line of a scene), where Camera::project would redo the orbit's
// trigonometry and the view and projection matrices for each. The same numbers as the Camera's.
struct CameraView {
  CameraView(const Camera& camera, const Viewport& viewport);

  // Camera::project.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world) const;

  Viewport viewport;
  Eigen::Matrix4d view_projection;
  Eigen::Vector3d eye, forward, up;
  bool orthographic;
};

// Where a ray first meets the sphere |x - center| = radius, if it does (in front of its origin).
std::optional<Eigen::Vector3d> intersect_sphere(const Ray& ray,
                                                const Eigen::Vector3d& center = Eigen::Vector3d::Zero(),
                                                double radius = 1.0);

}  // namespace riemlab::render
