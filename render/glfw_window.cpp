#include "render/glfw_window.hpp"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <stdexcept>

namespace riemlab::render {
namespace {
void* glfw_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

bool named(const char* variable) {
  const char* value = std::getenv(variable);
  return value != nullptr && value[0] != '\0';
}
}  // namespace

bool GlfwWindow::display_available() { return named("DISPLAY") || named("WAYLAND_DISPLAY"); }

GlfwWindow::GlfwWindow(int width, int height, const std::string& title, bool visible) {
  if (!display_available()) {
    throw std::runtime_error("no display (DISPLAY is unset): a window cannot be opened here; "
                             "use `riemlab render` for offscreen images or run under xvfb-run");
  }
  if (glfwInit() != GLFW_TRUE) throw std::runtime_error("GLFW: glfwInit failed");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    glfwTerminate();
    throw std::runtime_error("GLFW: could not create a 3.3 core window");
  }
  make_current();
  gl_ = load_gl_functions(&glfw_proc, "GLFW");
  imgui_gl = &gl_;  // Dear ImGui's GL3 backend (the GUI's own context) draws through this table
}

GlfwWindow::~GlfwWindow() {
  if (imgui_gl == &gl_) imgui_gl = nullptr;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindow::make_current() { glfwMakeContextCurrent(window_); }
bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }

int GlfwWindow::framebuffer_width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}
int GlfwWindow::framebuffer_height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

}  // namespace riemlab::render
