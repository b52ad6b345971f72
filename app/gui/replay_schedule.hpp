// Input for the window loop beyond the live window's: replayed events (--events) handed out frame
// by frame, and the rule that splits a click over two frames for Dear ImGui.
#pragma once

#include <map>
#include <vector>

#include "app/gui/input_event.hpp"

namespace riemlab::gui {

// Replayed events, handed out frame by frame.
class ReplaySchedule {
 public:
  explicit ReplaySchedule(std::vector<InputEvent> events);
  // The events of `frame` (each is handed out once).
  std::vector<InputEvent> take(int frame);
  // The last frame that still has events, or -1.
  int last_frame() const { return by_frame_.empty() ? -1 : by_frame_.rbegin()->first; }

 private:
  std::map<int, std::vector<InputEvent>> by_frame_;
};

// Dear ImGui 1.86 samples the mouse buttons once per frame: a press and a release of the same
// button in one frame would be lost. Returns the events up to such a release; the release and
// everything after it go to `later`, for the next frame.
std::vector<InputEvent> split_clicks(std::vector<InputEvent> events, std::vector<InputEvent>& later);

}  // namespace riemlab::gui
