#include "app/gui/sphere_picking.hpp"

#include <cmath>
#include <limits>

namespace riemlab::gui {

Eigen::Vector3d sphere_point_under(const render::Camera& camera, const render::Viewport& viewport,
                                   const Eigen::Vector2d& pixel) {
  const render::Ray ray = camera.unproject(pixel, viewport);
  if (const auto hit = render::intersect_sphere(ray)) return hit->normalized();
  // A miss: the point of the silhouette (the horizon seen from the eye) towards the ray.
  if (camera.orthographic) {
    // The silhouette is the great circle across the view direction.
    const Eigen::Vector3d across = ray.origin - ray.origin.dot(ray.direction) * ray.direction;
    if (across.norm() > 1e-12) return across.normalized();
    return camera.up();
  }
  // Perspective: the circle of tangent points x . eye = 1, centred at eye / |eye|^2.
  const Eigen::Vector3d eye = ray.origin;
  const double d = eye.norm();
  if (d <= 1.0 + 1e-9) return ray.direction;  // an eye inside the sphere sees no silhouette
  const Eigen::Vector3d axis = eye / d;
  Eigen::Vector3d across = ray.direction - ray.direction.dot(axis) * axis;
  if (across.norm() < 1e-12) across = camera.up();
  return (axis / d + std::sqrt(1.0 - 1.0 / (d * d)) * across.normalized()).normalized();
}

std::optional<Eigen::Vector3d> tangent_plane_point_under(const render::Camera& camera,
                                                         const render::Viewport& viewport,
                                                         const Eigen::Vector2d& pixel,
                                                         const Eigen::Vector3d& mu) {
  const render::Ray ray = camera.unproject(pixel, viewport);
  const double along = ray.direction.dot(mu);
  if (std::abs(along) < 1e-6) return std::nullopt;
  const double t = (1.0 - ray.origin.dot(mu)) / along;
  if (t <= 0.0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

std::optional<Eigen::Vector3d> view_plane_point_under(const render::Camera& camera, const render::Viewport& viewport,
                                                      const Eigen::Vector2d& pixel, const Eigen::Vector3d& point) {
  const render::Ray ray = camera.unproject(pixel, viewport);
  const Eigen::Vector3d normal = camera.forward();
  const double along = ray.direction.dot(normal);
  if (std::abs(along) < 1e-9) return std::nullopt;
  const double t = (point - ray.origin).dot(normal) / along;
  if (!(t > 0.0)) return std::nullopt;
  return ray.origin + t * ray.direction;
}

std::optional<Eigen::Vector3d> drag_target(const Handle& handle, const render::Camera& camera,
                                           const render::Viewport& viewport,
                                           const Eigen::Vector2d& pixel) {
  if (handle.in_view_plane) return view_plane_point_under(camera, viewport, pixel, handle.position);
  if (handle.plane_at) return tangent_plane_point_under(camera, viewport, pixel, *handle.plane_at);
  return sphere_point_under(camera, viewport, pixel);
}

bool faces_camera(const render::Camera& camera, const Eigen::Vector3d& point) {
  if (camera.orthographic) return point.dot(-camera.forward()) > 0.0;
  return point.dot(camera.eye() - point) > 0.0;
}

std::optional<std::size_t> pick_handle(const std::vector<Handle>& handles,
                                       const render::Camera& camera,
                                       const render::Viewport& viewport,
                                       const Eigen::Vector2d& pixel, double radius_pixels) {
  std::optional<std::size_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < handles.size(); ++i) {
    if (!handles[i].in_view_plane && !faces_camera(camera, handles[i].plane_at.value_or(handles[i].position))) continue;
    const auto projected = camera.project(handles[i].position, viewport);
    if (!projected) continue;
    const double d = (*projected - pixel).norm();
    if (d <= radius_pixels && d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace riemlab::gui
