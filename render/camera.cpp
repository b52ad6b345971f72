#include "render/camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace riemlab::render {
namespace {
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
}  // namespace

Eigen::Vector3d Camera::eye() const { return target - distance * forward(); }

Eigen::Vector3d Camera::forward() const {
  const double az = radians(azimuth_deg), el = radians(elevation_deg);
  return -Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

// Horizontal and well defined at every elevation, including +-90 degrees.
Eigen::Vector3d Camera::right() const {
  const double az = radians(azimuth_deg);
  return Eigen::Vector3d(-std::sin(az), std::cos(az), 0.0);
}

Eigen::Vector3d Camera::up() const { return right().cross(forward()); }

double Camera::near_plane() const { return std::max(0.01, 0.05 * distance); }
double Camera::far_plane() const { return 10.0 * distance + 10.0; }

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = forward(), r = right(), u = up(), e = eye();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double n = near_plane(), f = far_plane();
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (orthographic) {
    const double top = ortho_height / 2.0, right_edge = top * aspect;
    p(0, 0) = 1.0 / right_edge;
    p(1, 1) = 1.0 / top;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  } else {
    const double t = 1.0 / std::tan(radians(fov_deg) / 2.0);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
  }
  return p;
}

Eigen::Matrix4d Camera::view_projection(const Viewport& viewport) const {
  return projection(viewport.aspect()) * view();
}

namespace {
std::optional<Eigen::Vector2d> project_with(const Eigen::Matrix4d& view_projection,
                                            const Eigen::Vector3d& world, const Viewport& viewport) {
  const Eigen::Vector4d clip = view_projection * world.homogeneous();
  if (clip.w() <= 1e-12) return std::nullopt;
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  return Eigen::Vector2d((x_ndc + 1.0) * 0.5 * viewport.width,
                         (1.0 - y_ndc) * 0.5 * viewport.height);
}
}  // namespace

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world,
                                               const Viewport& viewport) const {
  return project_with(view_projection(viewport), world, viewport);
}

CameraView::CameraView(const Camera& camera, const Viewport& viewport_)
    : viewport(viewport_),
      view_projection(camera.view_projection(viewport_)),
      eye(camera.eye()),
      forward(camera.forward()),
      up(camera.up()),
      orthographic(camera.orthographic) {}

std::optional<Eigen::Vector2d> CameraView::project(const Eigen::Vector3d& world) const {
  return project_with(view_projection, world, viewport);
}

Ray Camera::unproject(const Eigen::Vector2d& pixel, const Viewport& viewport) const {
  const double x_ndc = 2.0 * pixel.x() / viewport.width - 1.0;
  const double y_ndc = 1.0 - 2.0 * pixel.y() / viewport.height;
  const double aspect = viewport.aspect();
  if (orthographic) {
    const double half_h = ortho_height / 2.0;
    const Eigen::Vector3d origin =
        eye() + right() * (x_ndc * half_h * aspect) + up() * (y_ndc * half_h);
    return {origin, forward()};
  }
  const double t = std::tan(radians(fov_deg) / 2.0);
  const Eigen::Vector3d d = forward() + right() * (x_ndc * t * aspect) + up() * (y_ndc * t);
  return {eye(), d.normalized()};
}

std::optional<Eigen::Vector3d> intersect_sphere(const Ray& ray, const Eigen::Vector3d& center,
                                                double radius) {
  const Eigen::Vector3d oc = ray.origin - center;
  const double b = oc.dot(ray.direction);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  double t = -b - s;
  if (t < 0.0) t = -b + s;
  if (t < 0.0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

}  // namespace riemlab::render
