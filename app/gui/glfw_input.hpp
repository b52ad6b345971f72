// Live input: GLFW's callbacks turned into InputEvents for the frame being prepared. The
// collector also keeps every event it saw, for --record-events.
#pragma once

#include <vector>

#include "app/gui/input_event.hpp"

struct GLFWwindow;

namespace riemlab::gui {

class GlfwInput {
 public:
  explicit GlfwInput(GLFWwindow* window);  // installs the callbacks
  ~GlfwInput();
  GlfwInput(const GlfwInput&) = delete;
  GlfwInput& operator=(const GlfwInput&) = delete;

  // Polls GLFW and returns the events that arrived, stamped with `frame`.
  std::vector<InputEvent> poll(int frame);

  const std::vector<InputEvent>& recorded() const { return recorded_; }

  void push(InputEvent event);  // used by the callbacks

 private:
  GLFWwindow* window_;
  int frame_ = 0;
  std::vector<InputEvent> pending_;
  std::vector<InputEvent> recorded_;
};

}  // namespace riemlab::gui
