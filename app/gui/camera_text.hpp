// The camera as JSON text (the scene files' "camera" object), for copying to the clipboard.
#pragma once

#include <string>

#include "render/camera.hpp"

namespace riemlab::gui {

std::string camera_to_json_text(const render::Camera& camera);

}  // namespace riemlab::gui
