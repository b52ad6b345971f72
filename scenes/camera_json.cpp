#include "scenes/camera_json.hpp"

#include <cmath>

#include "scenes/json_fields.hpp"

namespace riemlab::scenes {

json::Value camera_to_json(const render::Camera& c) {
  json::Value v;
  v.set("azimuth_deg", c.azimuth_deg);
  v.set("elevation_deg", c.elevation_deg);
  v.set("distance", c.distance);
  v.set("target", json::Value::Array{c.target.x(), c.target.y(), c.target.z()});
  v.set("projection", c.orthographic ? "orthographic" : "perspective");
  v.set("fov_deg", c.fov_deg);
  v.set("ortho_height", c.ortho_height);
  return v;
}

render::Camera camera_from_json(const json::Value& v) {
  check_members(v, {"azimuth_deg", "elevation_deg", "distance", "target", "projection", "fov_deg",
                    "ortho_height"});
  render::Camera c;
  // Any angle, reduced to (-360, 360): the same direction, and degrees * pi stays finite.
  if (const auto* x = v.find("azimuth_deg")) c.azimuth_deg = std::fmod(x->number(), 360.0);
  if (const auto* x = v.find("elevation_deg")) c.elevation_deg = read_number_in(*x, -90.0, 90.0);
  if (const auto* x = v.find("distance")) {
    c.distance = read_number_in(*x, render::kMinCameraDistance, render::kMaxCameraDistance);
  }
  if (const auto* x = v.find("target")) c.target = read_position(*x);
  if (const auto* x = v.find("projection")) {
    c.orthographic = read_choice(*x, {"perspective", "orthographic"}) == 1;
  }
  if (const auto* x = v.find("fov_deg")) {
    c.fov_deg = read_number_in(*x, render::kMinFovDeg, render::kMaxFovDeg);
  }
  if (const auto* x = v.find("ortho_height")) {
    c.ortho_height = read_number_in(*x, render::kMinOrthoHeight, render::kMaxOrthoHeight);
  }
  return c;
}

}  // namespace riemlab::scenes
