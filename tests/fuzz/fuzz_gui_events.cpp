// Fuzz target: a GUI events file (`riemlab gui --events FILE`, docs/gui.md), parsed as the
// explorer reads it (app/gui/input_event.hpp). Promises: a bad list is a json::ParseError or a
// json::TypeError naming the entry; a list that parses is within the limits and survives the
// round trip of --record-events (events_to_json, then parse_events).
#include <string>
#include <vector>

#include "app/gui/input_event.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input) {
  std::vector<gui::InputEvent> events;
  try {
    const json::Value list = json::parse(input, "events.json");
    if (!list.is_array()) throw json::TypeError("events.json: an event list must be a JSON array");
    events = gui::parse_events(list);
  } catch (const json::ParseError& e) {
    return error_outcome(e.what());
  } catch (const json::TypeError& e) {
    return error_outcome(e.what());
  }
  if (events.size() > static_cast<std::size_t>(gui::kMaxReplayEvents)) broken_promise("too many events");
  for (const gui::InputEvent& e : events) {
    if (e.frame < 0 || e.frame > gui::kMaxReplayFrame) broken_promise("a frame beyond the limit");
    if (e.type == gui::EventType::key && gui::key_code(e.key) < 0) broken_promise("an unknown key");
  }
  const std::vector<gui::InputEvent> again =
      gui::parse_events(json::parse(json::dump(gui::events_to_json(events)), "recorded.json"));
  if (again.size() != events.size()) broken_promise("the recorded list has another length");
  for (std::size_t i = 0; i < events.size(); ++i) {
    const gui::InputEvent &a = events[i], &b = again[i];
    if (a.frame != b.frame || a.type != b.type || a.key != b.key || a.name != b.name ||
        a.path != b.path || a.value != b.value || a.button != b.button || !(a.data == b.data)) {
      broken_promise("event " + std::to_string(i) + " changed in the record-and-replay round trip");
    }
  }
  return "ok: " + std::to_string(events.size()) + " events";
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_ENTRY_POINT
