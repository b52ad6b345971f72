#include "app/gui/camera_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace riemlab::gui {

void orbit(render::Camera& camera, double dx_pixels, double dy_pixels,
           const CameraControls& controls) {
  camera.azimuth_deg = std::remainder(camera.azimuth_deg - dx_pixels * controls.degrees_per_pixel, 360.0);
  camera.elevation_deg =
      std::clamp(camera.elevation_deg + dy_pixels * controls.degrees_per_pixel, -89.0, 89.0);
}

void pan(render::Camera& camera, double dx_pixels, double dy_pixels, int viewport_height) {
  const double height = std::max(1, viewport_height);
  // World units per pixel at the target's depth.
  const double visible_height =
      camera.orthographic
          ? camera.ortho_height
          : 2.0 * camera.distance * std::tan(camera.fov_deg * std::numbers::pi / 360.0);
  const double scale = visible_height / height;
  camera.target += scale * (-dx_pixels * camera.right() + dy_pixels * camera.up());
}

void zoom(render::Camera& camera, double notches, const CameraControls& controls) {
  const double factor = std::pow(controls.zoom_per_notch, notches);
  camera.distance = std::clamp(camera.distance * factor, controls.min_distance, controls.max_distance);
  camera.ortho_height = std::clamp(camera.ortho_height * factor, 0.2, 40.0);
}

}  // namespace riemlab::gui
