#include "app/gui/input_event.hpp"

#include <GLFW/glfw3.h>

#include <array>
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
  if (name.size() >= 2 && (name[0] == 'f' || name[0] == 'F')) {
    int n = 0;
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

std::vector<InputEvent> parse_events(const json::Value& list) {
  std::vector<InputEvent> events;
  events.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json::Value& e = list.at(i);
    InputEvent event;
    event.frame = e["frame"].integer();
    if (event.frame < 0) {
      throw json::TypeError(e["frame"].path() + ": a frame number must be >= 0 (got " +
                            std::to_string(event.frame) + ")");
    }
    event.type = parse_type(e["type"]);
    event.x = e.number_or("x", 0.0);
    event.y = e.number_or("y", 0.0);
    event.shift = e.bool_or("shift", false);
    event.ctrl = e.bool_or("ctrl", false);
    switch (event.type) {
      case EventType::mouse_down:
      case EventType::mouse_up:
        event.x = e["x"].number();
        event.y = e["y"].number();
        event.button = e.contains("button") ? e["button"].integer() : 0;
        if (event.button < 0 || event.button > 2) {
          throw json::TypeError(e["button"].path() + ": button must be 0 (left), 1 (right) or 2 "
                                "(middle), got " + std::to_string(event.button));
        }
        break;
      case EventType::mouse_move:
        event.x = e["x"].number();
        event.y = e["y"].number();
        break;
      case EventType::scroll:
        event.dx = e.number_or("dx", 0.0);
        event.dy = e.number_or("dy", 0.0);
        break;
      case EventType::key:
        event.key = e["key"].string();
        if (key_code(event.key) < 0) {
          throw json::TypeError(e["key"].path() + ": unknown key '" + event.key +
                                "' (letters, digits, f1-f12, space, escape, enter, tab, ...)");
        }
        break;
      case EventType::text:
        event.name = e["text"].string();
        break;
      case EventType::toggle:
        event.name = e["name"].string();
        if (const json::Value* v = e.find("value")) event.value = v->as_bool();
        break;
      case EventType::command:
        event.name = e["name"].string();
        event.path = e.string_or("path", "");
        break;
      case EventType::edit:
        event.path = e["path"].string();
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
