// Picking and dragging points on the unit sphere with the mouse: the cursor's ray (the camera's
// unproject) meets the sphere (ray-sphere); off the silhouette, the point of the sphere nearest
// to the ray is taken, so that a drag slides smoothly over the horizon instead of jumping.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/camera.hpp"

namespace riemlab::gui {

// Something the mouse can grab: a point on the sphere (a mean, a point g or h, an end of an
// ellipse's axis). `id` tells the scene state which parameter it is.
struct Handle {
  std::string id;
  Eigen::Vector3d position;  // on the unit sphere, or on the tangent plane at `plane_at`
  std::string label;         // shown while hovering or dragging
  // Set for a point of the tangent plane T_mu S^2 (an end of an ellipse's axis, drawn on the
  // plane): it is dragged within that plane, not along the sphere.
  std::optional<Eigen::Vector3d> plane_at;
  // Set for a point in space (a frame's origin in the data mode's orientation panel): it is
  // dragged within the plane through it facing the camera, and never hidden by the sphere.
  bool in_view_plane = false;
};

// The point of the unit sphere under a pixel: the first hit of the ray, or, if the ray misses,
// the sphere's point nearest to it (on the silhouette).
Eigen::Vector3d sphere_point_under(const render::Camera& camera, const render::Viewport& viewport,
                                   const Eigen::Vector2d& pixel);

// Where the ray through a pixel meets the tangent plane at mu (x . mu = 1), if in front of the
// eye and not grazing.
std::optional<Eigen::Vector3d> tangent_plane_point_under(const render::Camera& camera,
                                                         const render::Viewport& viewport,
                                                         const Eigen::Vector2d& pixel,
                                                         const Eigen::Vector3d& mu);

// Where the ray through a pixel meets the plane through `point` facing the camera.
std::optional<Eigen::Vector3d> view_plane_point_under(const render::Camera& camera, const render::Viewport& viewport,
                                                      const Eigen::Vector2d& pixel, const Eigen::Vector3d& point);

// Where a handle goes when dragged to a pixel: along the sphere, within its tangent plane, or
// within the view's plane through it.
std::optional<Eigen::Vector3d> drag_target(const Handle& handle, const render::Camera& camera,
                                           const render::Viewport& viewport,
                                           const Eigen::Vector2d& pixel);

// True if a point of the unit sphere faces the camera (is not hidden by the sphere itself).
bool faces_camera(const render::Camera& camera, const Eigen::Vector3d& point);

// The visible handle nearest to the pixel within `radius_pixels`, if any.
std::optional<std::size_t> pick_handle(const std::vector<Handle>& handles,
                                       const render::Camera& camera,
                                       const render::Viewport& viewport,
                                       const Eigen::Vector2d& pixel, double radius_pixels = 14.0);

}  // namespace riemlab::gui
