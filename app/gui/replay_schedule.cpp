#include "app/gui/replay_schedule.hpp"

#include <set>
#include <utility>

namespace riemlab::gui {

ReplaySchedule::ReplaySchedule(std::vector<InputEvent> events) {
  for (InputEvent& e : events) by_frame_[e.frame].push_back(std::move(e));
}

std::vector<InputEvent> ReplaySchedule::take(int frame) {
  auto it = by_frame_.find(frame);
  if (it == by_frame_.end()) return {};
  std::vector<InputEvent> events = std::move(it->second);
  by_frame_.erase(it);
  return events;
}

std::vector<InputEvent> split_clicks(std::vector<InputEvent> events, std::vector<InputEvent>& later) {
  std::vector<InputEvent> now;
  std::set<int> pressed;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const InputEvent& e = events[i];
    if (e.type == EventType::mouse_up && pressed.count(e.button)) {
      later.insert(later.end(), events.begin() + static_cast<std::ptrdiff_t>(i), events.end());
      return now;
    }
    if (e.type == EventType::mouse_down) pressed.insert(e.button);
    now.push_back(e);
  }
  return now;
}

}  // namespace riemlab::gui
