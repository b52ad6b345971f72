// Input events: what a person does with the mouse and keyboard (and a few semantic actions),
// stamped with the frame they happen in. Live input from the window and a replayed list of
// events go through exactly the same path (explorer.cpp), so a replay drives the GUI as a person
// would. The JSON format of a replay file is documented in docs/gui.md.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/json.hpp"

namespace riemlab::gui {

enum class EventType {
  mouse_down,  // button pressed at (x, y)
  mouse_up,    // button released at (x, y)
  mouse_move,  // cursor moved to (x, y)
  scroll,      // wheel turned by (dx, dy) notches, cursor at (x, y)
  key,         // key pressed (and released one frame later)
  text,        // characters typed (into the focused text field)
  toggle,      // a named switch flipped, or set to `value`
  command,     // a named action (open, save, screenshot, step, reset_view, copy_camera, quit)
  edit,        // a parameter of the scene file set to a value (`path`, `value`)
};

std::string_view event_type_name(EventType type);

struct InputEvent {
  int frame = 0;            // the frame in which the event is handled, from 0
  EventType type = EventType::mouse_move;
  double x = 0.0, y = 0.0;  // cursor, window pixels (x right, y down)
  int button = 0;           // 0 left, 1 right, 2 middle
  double dx = 0.0, dy = 0.0;  // scroll
  std::string key;          // key: a name ("r", "space", "escape", "f1", ...)
  bool shift = false, ctrl = false;  // modifiers held with a key or mouse event
  std::string name;         // toggle / command name; text: the characters
  std::optional<bool> value;  // toggle: the value to set (flip if absent)
  std::string path;         // command: a file for open / save / screenshot; edit: a parameter
  json::Value data;         // edit: the new value
};

// Limits of a replay list (docs/scene-format.md, "Limits"): each event is handled in a frame of
// the window's loop, so the number of events and the last frame bound a replay's time.
inline constexpr int kMaxReplayEvents = 1'000;
inline constexpr int kMaxReplayFrame = 10'000'000;  // as `riemlab gui --frames`
inline constexpr double kMaxEventCoordinate = 1e5;  // window pixels, either way
inline constexpr double kMaxScrollNotches = 100.0;  // one scroll event, either way
inline constexpr std::size_t kMaxEventText = 4'096;  // bytes of a key, text, name or path

// Parses a replay list: a JSON array of event objects. Throws json::TypeError / json::ParseError
// naming the offending entry (e.g. "[3].type: unknown event type 'drag'"; read_event_file puts
// the file's name first): an unknown type, key, button or member, or a value beyond a limit.
std::vector<InputEvent> parse_events(const json::Value& list);
std::vector<InputEvent> read_event_file(const std::string& path);

// The inverse of parse_events, for recording live input (--record-events).
json::Value events_to_json(const std::vector<InputEvent>& events);

// Key names <-> GLFW key codes (which are also Dear ImGui 1.86's io.KeysDown indices).
// key_code returns -1 for an unknown name; key_name returns "" for an unnamed code.
int key_code(std::string_view name);
std::string key_name(int code);

}  // namespace riemlab::gui
