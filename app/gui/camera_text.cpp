#include "app/gui/camera_text.hpp"

#include "scenes/camera_json.hpp"

namespace riemlab::gui {

// The scene files' camera object (scenes/camera_json.hpp), so it can be pasted into one.
std::string camera_to_json_text(const render::Camera& camera) {
  return json::dump(scenes::camera_to_json(camera));
}

}  // namespace riemlab::gui
