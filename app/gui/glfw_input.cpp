#include "app/gui/glfw_input.hpp"

#include <GLFW/glfw3.h>

namespace riemlab::gui {
namespace {

GlfwInput& input_of(GLFWwindow* window) {
  return *static_cast<GlfwInput*>(glfwGetWindowUserPointer(window));
}

InputEvent at_cursor(GLFWwindow* window, EventType type) {
  InputEvent e;
  e.type = type;
  glfwGetCursorPos(window, &e.x, &e.y);
  e.shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
            glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  e.ctrl = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
           glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  return e;
}

void on_cursor(GLFWwindow* window, double, double) {
  input_of(window).push(at_cursor(window, EventType::mouse_move));
}

void on_button(GLFWwindow* window, int button, int action, int) {
  if (button < 0 || button > 2) return;
  InputEvent e = at_cursor(window, action == GLFW_PRESS ? EventType::mouse_down : EventType::mouse_up);
  e.button = button;
  input_of(window).push(e);
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
  InputEvent e = at_cursor(window, EventType::scroll);
  e.dx = dx;
  e.dy = dy;
  input_of(window).push(e);
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  const std::string name = key_name(key);
  if (name.empty()) return;
  InputEvent e;
  e.type = EventType::key;
  e.key = name;
  e.shift = (mods & GLFW_MOD_SHIFT) != 0;
  e.ctrl = (mods & GLFW_MOD_CONTROL) != 0;
  input_of(window).push(e);
}

void on_char(GLFWwindow* window, unsigned int codepoint) {
  if (codepoint < 32 || codepoint > 126) return;  // printable ASCII: paths and numbers
  InputEvent e;
  e.type = EventType::text;
  e.name = std::string(1, static_cast<char>(codepoint));
  input_of(window).push(e);
}

}  // namespace

GlfwInput::GlfwInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetCursorPosCallback(window, on_cursor);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetKeyCallback(window, on_key);
  glfwSetCharCallback(window, on_char);
}

GlfwInput::~GlfwInput() {
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetMouseButtonCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetKeyCallback(window_, nullptr);
  glfwSetCharCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

void GlfwInput::push(InputEvent event) {
  event.frame = frame_;
  pending_.push_back(event);
  recorded_.push_back(std::move(event));
}

std::vector<InputEvent> GlfwInput::poll(int frame) {
  frame_ = frame;
  glfwPollEvents();
  std::vector<InputEvent> events;
  events.swap(pending_);
  return events;
}

}  // namespace riemlab::gui
