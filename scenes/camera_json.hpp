// The camera as JSON text, for scene files and for saving/restoring a view in the GUI:
//   {"azimuth_deg": 30, "elevation_deg": 25, "distance": 4, "target": [0, 0, 0],
//    "projection": "perspective", "fov_deg": 35, "ortho_height": 2.6}
// Every member is optional (defaults: render::Camera's); unknown members are errors.
#pragma once

#include "engine/io/json.hpp"
#include "render/camera.hpp"

namespace riemlab::scenes {

json::Value camera_to_json(const render::Camera& camera);
// Throws SceneFileError naming the member for a wrong type, an unknown member or a value out of
// range (distance > 0, elevation in [-90, 90], fov in (0, 180), ortho_height > 0).
render::Camera camera_from_json(const json::Value& value);

}  // namespace riemlab::scenes
