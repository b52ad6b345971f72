// What the sources of the bimanual figures share (fig_bimanual_*.cpp, pose_snapshots.cpp),
// internal to the figures: an optional number parameter, a number written with fixed decimals,
// a pose's frame of axes, and the default view of the poses.
#pragma once

#include <string>

#include <Eigen/Core>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/io/json.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::figures::detail {

// p[key], a number in [low, high], or `fallback` without it.
inline double number_or(const json::Value& p, const char* key, double fallback, double low, double high) {
  const json::Value* v = p.find(key);
  return v ? read_number_in(*v, low, high) : fallback;
}

inline std::string fixed(double x, int decimals = 3) { return style::number(x, decimals); }

// Axes (x1 red, x2 green, x3 blue) `length` long at `origin`, the columns of `axes`.
inline render::Frame frame_at(const Eigen::Vector3d& origin, const Eigen::Matrix3d& axes, double length,
                              float width) {
  render::Frame f;
  f.origin = to_float(origin);
  f.axes = (axes * length).cast<float>();
  f.width = width;
  return f;
}

// The default view: from behind the robot, above its right shoulder, so that the left hand is on
// the left (Sec. IV: "left and right seen from the robot's perspective").
inline render::Camera default_pose_camera(const Eigen::Vector3d& target) {
  render::Camera c;
  c.azimuth_deg = 200.0;
  c.elevation_deg = 28.0;
  c.distance = 1.6;
  c.fov_deg = 38.0;
  c.target = target;
  return c;
}

}  // namespace riemlab::figures::detail
