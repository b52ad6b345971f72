// The GUI's own Dear ImGui platform layer, in place of imgui_impl_glfw: each frame it hands ImGui
// the display size, the time step and the frame's input events. Live input (GLFW callbacks,
// glfw_input.cpp) and replayed events feed the same InputEvent stream, so a replay clicks
// buttons and drags sliders exactly as a person would.
#pragma once

#include <vector>

#include "app/gui/input_event.hpp"

namespace riemlab::gui {

class ImGuiPlatform {
 public:
  ImGuiPlatform();  // needs a current ImGui context: sets the key map, no ini file

  // Before ImGui::NewFrame: display size in pixels, seconds since the last frame, and the events
  // of this frame in order. Keys pressed by a `key` event are released at the next frame.
  void new_frame(int width, int height, double delta_seconds, const std::vector<InputEvent>& events);

 private:
  std::vector<int> keys_to_release_;
};

}  // namespace riemlab::gui
