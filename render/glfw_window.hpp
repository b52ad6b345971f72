// The window provider: a GLFW window with a 3.3 core, forward-compatible context. Never calls
// glfwInit without a display: construction throws std::runtime_error if DISPLAY (and
// WAYLAND_DISPLAY) are unset. Built as riemlab_render_window, so offscreen binaries skip GLFW.
#pragma once

#include <string>

#include "render/gl_context.hpp"

struct GLFWwindow;

namespace riemlab::render {

class GlfwWindow final : public GlContext {
 public:
  GlfwWindow(int width, int height, const std::string& title, bool visible = true);
  ~GlfwWindow() override;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // True if a window could be opened here (a display is named in the environment).
  static bool display_available();

  void make_current() override;
  const GlFunctions& gl() const override { return gl_; }
  std::string provider() const override { return "GLFW"; }

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap_buffers();
  // Framebuffer size in pixels (may differ from the window size on high-DPI screens).
  int framebuffer_width() const;
  int framebuffer_height() const;

 private:
  GLFWwindow* window_ = nullptr;
  GlFunctions gl_;
};

}  // namespace riemlab::render
