// Mouse control of the orbit camera: drag to orbit (azimuth, elevation), drag with the right or
// middle button (or shift) to pan the target in the view plane, scroll to zoom, reset to the
// scene's own camera. Pure functions of the camera and the mouse motion in pixels.
#pragma once

#include "render/camera.hpp"

namespace riemlab::gui {

struct CameraControls {
  double degrees_per_pixel = 0.35;  // orbit speed
  double zoom_per_notch = 0.9;      // distance (or ortho height) factor per scroll notch up
  double min_distance = 1.3;        // stay outside the unit sphere
  double max_distance = 40.0;
};

// Orbits: dragging right turns the world to the right (azimuth decreases), dragging down tilts
// it towards the viewer (elevation increases); elevation stays within [-89, 89] degrees.
void orbit(render::Camera& camera, double dx_pixels, double dy_pixels,
           const CameraControls& controls = {});

// Pans the target so that the world point under the cursor follows it (exact at the target's
// depth), for a viewport `height` pixels tall.
void pan(render::Camera& camera, double dx_pixels, double dy_pixels, int viewport_height);

// Zooms by `notches` scroll steps (positive: closer).
void zoom(render::Camera& camera, double notches, const CameraControls& controls = {});

}  // namespace riemlab::gui
