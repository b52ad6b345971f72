#include "app/gui/input_event.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

namespace riemlab::gui {
namespace {

constexpr std::array<std::pair<EventType, std::string_view>, 9> kTypeNames = {{
    {EventType::mouse_down, "mouse_down"},
    {EventType::mouse_up, "mouse_up"},
    {EventType::mouse_move, "mouse_move"},
    {EventType::scroll, "scroll"},
    {EventType::key, "key"},
    {EventType::text, "text"},
    {EventType::toggle, "toggle"},
    {EventType::command, "command"},
    {EventType::edit, "edit"},
}};

// Named keys besides the letters a-z and digits 0-9.
constexpr std::array<std::pair<std::string_view, int>, 20> kNamedKeys = {{
    {"space", GLFW_KEY_SPACE},       {"escape", GLFW_KEY_ESCAPE},
    {"enter", GLFW_KEY_ENTER},       {"tab", GLFW_KEY_TAB},
    {"backspace", GLFW_KEY_BACKSPACE}, {"delete", GLFW_KEY_DELETE},
    {"insert", GLFW_KEY_INSERT},     {"left", GLFW_KEY_LEFT},
    {"right", GLFW_KEY_RIGHT},       {"up", GLFW_KEY_UP},
    {"down", GLFW_KEY_DOWN},         {"page_up", GLFW_KEY_PAGE_UP},
    {"page_down", GLFW_KEY_PAGE_DOWN}, {"home", GLFW_KEY_HOME},
    {"end", GLFW_KEY_END},           {"keypad_enter", GLFW_KEY_KP_ENTER},
    {"left_shift", GLFW_KEY_LEFT_SHIFT}, {"right_shift", GLFW_KEY_RIGHT_SHIFT},
    {"left_ctrl", GLFW_KEY_LEFT_CONTROL}, {"right_ctrl", GLFW_KEY_RIGHT_CONTROL},
}};

EventType parse_type(const json::Value& v) {
  const std::string name = v.string();
  for (const auto& [type, type_name] : kTypeNames) {
    if (type_name == name) return type;
  }
  throw json::TypeError(v.path() + ": unknown event type '" + name +
                        "' (expected mouse_down, mouse_up, mouse_move, scroll, key, text, toggle "
                        "command or edit)");
}

}  // namespace

std::string_view event_type_name(EventType type) {
  for (const auto& [t, name] : kTypeNames) {
    if (t == type) return name;
  }
  return "?";
}

int key_code(std::string_view name) {
  if (name.size() == 1) {
    const char c = name[0];
    if (c >= 'a' && c <= 'z') return GLFW_KEY_A + (c - 'a');
    if (c >= 'A' && c <= 'Z') return GLFW_KEY_A + (c - 'A');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
  }
  if (name.size() >= 2 && name.size() <= 3 && (name[0] == 'f' || name[0] == 'F')) {
    int n = 0;  // f1 .. f12: at most two digits
    for (std::size_t i = 1; i < name.size(); ++i) {
      if (name[i] < '0' || name[i] > '9') return -1;
      n = 10 * n + (name[i] - '0');
    }
    if (n >= 1 && n <= 12) return GLFW_KEY_F1 + n - 1;
    return -1;
  }
  for (const auto& [key, code] : kNamedKeys) {
    if (key == name) return code;
  }
  return -1;
}

std::string key_name(int code) {
  if (code >= GLFW_KEY_A && code <= GLFW_KEY_Z) return std::string(1, static_cast<char>('a' + code - GLFW_KEY_A));
  if (code >= GLFW_KEY_0 && code <= GLFW_KEY_9) return std::string(1, static_cast<char>('0' + code - GLFW_KEY_0));
  if (code >= GLFW_KEY_F1 && code < GLFW_KEY_F1 + 12) return std::string("f").append(std::to_string(code - GLFW_KEY_F1 + 1));
  for (const auto& [key, c] : kNamedKeys) {
    if (c == code) return std::string(key);
  }
  return "";
}

namespace {

// The members an event of each type may have (docs/gui.md); the cursor and the modifiers go
// with every type.
std::vector<std::string_view> allowed_members(EventType type) {
  std::vector<std::string_view> names = {"frame", "type", "x", "y", "shift", "ctrl"};
  switch (type) {
    case EventType::mouse_down:
    case EventType::mouse_up:
    case EventType::mouse_move: names.push_back("button"); break;  // a move's: ignored
    case EventType::scroll: names.insert(names.end(), {"dx", "dy"}); break;
    case EventType::key: names.push_back("key"); break;
    case EventType::text: names.push_back("text"); break;
    case EventType::toggle: names.insert(names.end(), {"name", "value"}); break;
    case EventType::command: names.insert(names.end(), {"name", "path"}); break;
    case EventType::edit: names.insert(names.end(), {"path", "value"}); break;
  }
  return names;
}

void check_members(const json::Value& e, EventType type) {
  const std::vector<std::string_view> allowed = allowed_members(type);
  for (const auto& [key, value] : e.as_object()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw json::TypeError(e.path() + ": unknown member '" + key + "' for a " +
                          std::string(event_type_name(type)) + " event (allowed: " + list + ")");
  }
}

std::string shown(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

double number_within(const json::Value& v, double limit, const char* what) {
  const double x = v.number();
  if (!(std::abs(x) <= limit)) {
    throw json::TypeError(v.path() + ": " + what + " " + shown(x) + " is beyond +-" + shown(limit));
  }
  return x;
}

double number_within_or(const json::Value& e, std::string_view key, double limit, const char* what) {
  const json::Value* v = e.find(key);
  return v != nullptr ? number_within(*v, limit, what) : 0.0;
}

std::string text_of(const json::Value& v, std::size_t limit) {
  std::string s = v.string();
  if (s.size() > limit) {
    throw json::TypeError(v.path() + ": a text of " + std::to_string(s.size()) + " bytes, at most " +
                          std::to_string(limit));
  }
  return s;
}

}  // namespace

std::vector<InputEvent> parse_events(const json::Value& list) {
  if (list.size() > static_cast<std::size_t>(kMaxReplayEvents)) {
    throw json::TypeError(list.path() + ": " + std::to_string(list.size()) + " events, at most " +
                          std::to_string(kMaxReplayEvents) + " in one replay list");
  }
  std::vector<InputEvent> events;
  events.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json::Value& e = list.at(i);
    if (!e.is_object()) throw json::TypeError(e.path() + ": expected an event object");
    InputEvent event;
    event.frame = e["frame"].integer();
    if (event.frame < 0 || event.frame > kMaxReplayFrame) {
      throw json::TypeError(e["frame"].path() + ": a frame number must be >= 0 and at most " +
                            std::to_string(kMaxReplayFrame) + " (got " +
                            std::to_string(event.frame) + ")");
    }
    event.type = parse_type(e["type"]);
    check_members(e, event.type);
    event.x = number_within_or(e, "x", kMaxEventCoordinate, "a window coordinate");
    event.y = number_within_or(e, "y", kMaxEventCoordinate, "a window coordinate");
    event.shift = e.bool_or("shift", false);
    event.ctrl = e.bool_or("ctrl", false);
    switch (event.type) {
      case EventType::mouse_down:
      case EventType::mouse_up:
        event.x = number_within(e["x"], kMaxEventCoordinate, "a window coordinate");
        event.y = number_within(e["y"], kMaxEventCoordinate, "a window coordinate");
        event.button = e.contains("button") ? e["button"].integer() : 0;
        if (event.button < 0 || event.button > 2) {
          throw json::TypeError(e["button"].path() + ": button must be 0 (left), 1 (right) or 2 "
                                "(middle), got " + std::to_string(event.button));
        }
        break;
      case EventType::mouse_move:
        event.x = number_within(e["x"], kMaxEventCoordinate, "a window coordinate");
        event.y = number_within(e["y"], kMaxEventCoordinate, "a window coordinate");
        break;
      case EventType::scroll:
        event.dx = number_within_or(e, "dx", kMaxScrollNotches, "a scroll of");
        event.dy = number_within_or(e, "dy", kMaxScrollNotches, "a scroll of");
        break;
      case EventType::key:
        event.key = text_of(e["key"], kMaxEventText);
        if (key_code(event.key) < 0) {
          throw json::TypeError(e["key"].path() + ": unknown key '" + event.key +
                                "' (letters, digits, f1-f12, space, escape, enter, tab, ...)");
        }
        break;
      case EventType::text:
        event.name = text_of(e["text"], kMaxEventText);
        break;
      case EventType::toggle:
        event.name = text_of(e["name"], kMaxEventText);
        if (const json::Value* v = e.find("value")) event.value = v->as_bool();
        break;
      case EventType::command:
        event.name = text_of(e["name"], kMaxEventText);
        if (const json::Value* v = e.find("path")) event.path = text_of(*v, kMaxEventText);
        break;
      case EventType::edit:
        event.path = text_of(e["path"], kMaxEventText);
        event.data = e["value"];
        break;
    }
    events.push_back(std::move(event));
  }
  return events;
}

std::vector<InputEvent> read_event_file(const std::string& path) {
  const json::Value list = json::parse_file(path);
  if (!list.is_array()) {
    throw json::TypeError(path + ": an event list must be a JSON array of event objects");
  }
  try {
    return parse_events(list);
  } catch (const json::TypeError& e) {  // "<file>:<line>: [3].frame: ...": the file named too
    throw json::TypeError(json::located(path, e), e.line);
  }
}

json::Value events_to_json(const std::vector<InputEvent>& events) {
  json::Value list = json::Value::Array{};
  for (const InputEvent& event : events) {
    json::Value e = json::Value::Object{};
    e.set("frame", event.frame);
    e.set("type", std::string(event_type_name(event.type)));
    switch (event.type) {
      case EventType::mouse_down:
      case EventType::mouse_up:
        e.set("x", event.x);
        e.set("y", event.y);
        e.set("button", event.button);
        break;
      case EventType::mouse_move:
        e.set("x", event.x);
        e.set("y", event.y);
        break;
      case EventType::scroll:
        e.set("x", event.x);
        e.set("y", event.y);
        e.set("dx", event.dx);
        e.set("dy", event.dy);
        break;
      case EventType::key: e.set("key", event.key); break;
      case EventType::text: e.set("text", event.name); break;
      case EventType::toggle:
        e.set("name", event.name);
        if (event.value) e.set("value", *event.value);
        break;
      case EventType::command:
        e.set("name", event.name);
        if (!event.path.empty()) e.set("path", event.path);
        break;
      case EventType::edit:
        e.set("path", event.path);
        e.set("value", event.data);
        break;
    }
    if (event.shift) e.set("shift", true);
    if (event.ctrl) e.set("ctrl", true);
    list.push_back(std::move(e));
  }
  return list;
}

}  // namespace riemlab::gui
