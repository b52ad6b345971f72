#include "app/gui/imgui_platform.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace riemlab::gui {

ImGuiPlatform::ImGuiPlatform() {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.BackendPlatformName = "riemlab_gui";
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_PageUp] = GLFW_KEY_PAGE_UP;
  io.KeyMap[ImGuiKey_PageDown] = GLFW_KEY_PAGE_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Insert] = GLFW_KEY_INSERT;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
  io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
  io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
}

void ImGuiPlatform::new_frame(int width, int height, double delta_seconds,
                              const std::vector<InputEvent>& events) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = static_cast<float>(std::max(delta_seconds, 1e-4));
  for (int code : keys_to_release_) io.KeysDown[code] = false;
  keys_to_release_.clear();

  for (const InputEvent& e : events) {
    switch (e.type) {
      case EventType::mouse_move:
        io.MousePos = ImVec2(static_cast<float>(e.x), static_cast<float>(e.y));
        break;
      case EventType::mouse_down:
      case EventType::mouse_up:
        io.MousePos = ImVec2(static_cast<float>(e.x), static_cast<float>(e.y));
        io.MouseDown[e.button] = e.type == EventType::mouse_down;
        break;
      case EventType::scroll:
        io.MouseWheel += static_cast<float>(e.dy);
        io.MouseWheelH += static_cast<float>(e.dx);
        break;
      case EventType::key: {
        const int code = key_code(e.key);
        if (code >= 0 && code < static_cast<int>(IM_ARRAYSIZE(io.KeysDown))) {
          io.KeysDown[code] = true;
          keys_to_release_.push_back(code);
        }
        break;
      }
      case EventType::text:
        io.AddInputCharactersUTF8(e.name.c_str());
        break;
      case EventType::toggle:
      case EventType::command:
      case EventType::edit:
        break;  // the explorer's, not ImGui's
    }
    if (e.type != EventType::text && e.type != EventType::toggle && e.type != EventType::command &&
        e.type != EventType::edit) {
      io.KeyShift = e.shift;
      io.KeyCtrl = e.ctrl;
    }
  }
}

}  // namespace riemlab::gui
