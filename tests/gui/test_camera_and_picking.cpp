// Mouse control of the camera, and picking / dragging points on the sphere through the camera's
// unproject and a ray-sphere intersection.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>

#include "app/gui/camera_controller.hpp"
#include "app/gui/sphere_picking.hpp"

using namespace riemlab;
using namespace riemlab::gui;

namespace {
render::Camera test_camera() {
  render::Camera c;
  c.azimuth_deg = 20.0;
  c.elevation_deg = 30.0;
  c.distance = 4.0;
  return c;
}
const render::Viewport kViewport{880, 800};
}  // namespace

TEST_CASE("orbit, pan and zoom", "[gui][camera]") {
  render::Camera c = test_camera();
  orbit(c, 100.0, -20.0);
  CHECK(c.azimuth_deg == Approx(20.0 - 35.0));
  CHECK(c.elevation_deg == Approx(30.0 - 7.0));
  orbit(c, 0.0, 10000.0);
  CHECK(c.elevation_deg == 89.0);  // clamped short of the pole, where the view would flip

  c = test_camera();
  const Eigen::Vector3d right = c.right();
  pan(c, -50.0, 0.0, kViewport.height);  // drag left: the target moves right, the world left
  CHECK(c.target.dot(right) > 0.0);
  CHECK(std::abs(c.target.dot(c.up())) < 1e-12);
  // A point at the target's depth follows the cursor: it lands 50 pixels to the left.
  render::Camera before = test_camera();
  const auto p0 = before.project(Eigen::Vector3d::Zero(), kViewport);
  const auto p1 = c.project(Eigen::Vector3d::Zero(), kViewport);
  REQUIRE(p0);
  REQUIRE(p1);
  CHECK((*p1 - *p0).x() == Approx(-50.0).margin(1e-6));

  c = test_camera();
  zoom(c, 1.0);
  CHECK(c.distance == Approx(3.6));
  zoom(c, 1000.0);
  CHECK(c.distance == Approx(CameraControls{}.min_distance));  // never inside the sphere
  zoom(c, -1000.0);
  CHECK(c.distance == Approx(CameraControls{}.max_distance));
}

TEST_CASE("the sphere point under a pixel", "[gui][picking]") {
  const render::Camera c = test_camera();
  // A visible point projects to a pixel whose ray comes back to the same point.
  const Eigen::Vector3d x = Eigen::Vector3d(0.3, 0.5, 0.8).normalized();
  REQUIRE(faces_camera(c, x));
  const auto pixel = c.project(x, kViewport);
  REQUIRE(pixel);
  CHECK((sphere_point_under(c, kViewport, *pixel) - x).norm() < 1e-9);
  // Off the sphere, the nearest point of the silhouette: a unit vector seen edge-on.
  const Eigen::Vector3d rim = sphere_point_under(c, kViewport, Eigen::Vector2d(5.0, 5.0));
  CHECK(rim.norm() == Approx(1.0));
  CHECK(std::abs(rim.dot((c.eye() - rim).normalized())) < 0.05);
  // The far side is hidden.
  CHECK_FALSE(faces_camera(c, -x));
}

TEST_CASE("picking the nearest visible handle", "[gui][picking]") {
  const render::Camera c = test_camera();
  const Eigen::Vector3d front = -c.forward();  // the point facing the eye
  const Eigen::Vector3d near_front = (front + 0.05 * c.right()).normalized();
  const std::vector<Handle> handles = {
      {"back", -front, "back", std::nullopt},
      {"front", front, "front", std::nullopt},
      {"near", near_front, "near", std::nullopt},
  };
  const auto pixel = c.project(front, kViewport);
  REQUIRE(pixel);
  CHECK(pick_handle(handles, c, kViewport, *pixel) == std::optional<std::size_t>(1));
  const auto near_pixel = c.project(near_front, kViewport);
  REQUIRE(near_pixel);
  CHECK(pick_handle(handles, c, kViewport, *near_pixel + Eigen::Vector2d(2, 1)) == std::optional<std::size_t>(2));
  // Nothing within reach far from every handle; the hidden one is never picked.
  CHECK_FALSE(pick_handle(handles, c, kViewport, Eigen::Vector2d(3, 3)).has_value());
  const std::vector<Handle> hidden = {{"back", -front, "back", std::nullopt}};
  CHECK_FALSE(pick_handle(hidden, c, kViewport, *pixel).has_value());
}

TEST_CASE("a handle on a tangent plane is dragged within that plane", "[gui][picking]") {
  const render::Camera c = test_camera();
  const Eigen::Vector3d mu = Eigen::Vector3d(0.2, 0.3, 0.9).normalized();
  const Handle h{"axis", mu, "axis", mu};
  const auto pixel = c.project(mu + 0.2 * mu.cross(Eigen::Vector3d::UnitZ()).normalized(), kViewport);
  REQUIRE(pixel);
  const auto q = drag_target(h, c, kViewport, *pixel);
  REQUIRE(q);
  CHECK(q->dot(mu) == Approx(1.0));  // on the plane x . mu = 1
  const auto back = c.project(*q, kViewport);
  REQUIRE(back);
  CHECK((*back - *pixel).norm() < 1e-6);
}
