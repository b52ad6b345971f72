// Replay files (docs/gui.md): parsing, errors that name the entry, and the round trip used by
// --record-events.
#include <catch2/catch.hpp>

#include "app/gui/frame_times.hpp"
#include "app/gui/gui_options.hpp"
#include "app/gui/input_event.hpp"
#include "app/gui/json_path.hpp"

using namespace riemlab;
using namespace riemlab::gui;

TEST_CASE("a replay list parses every event type", "[gui][events]") {
  const json::Value list = json::parse(R"([
    {"frame": 3, "type": "mouse_down", "x": 640, "y": 400, "button": 0},
    {"frame": 4, "type": "mouse_move", "x": 650.5, "y": 401},
    {"frame": 5, "type": "mouse_up", "x": 650, "y": 401, "button": 1},
    {"frame": 6, "type": "scroll", "x": 600, "y": 300, "dy": -2},
    {"frame": 7, "type": "key", "key": "r", "ctrl": true},
    {"frame": 8, "type": "text", "text": "abc"},
    {"frame": 9, "type": "toggle", "name": "parallel_transport", "value": false},
    {"frame": 9, "type": "toggle", "name": "tangent_planes"},
    {"frame": 10, "type": "command", "name": "open", "path": "x.json"},
    {"frame": 11, "type": "edit", "path": "parameters.steps", "value": 5}
  ])", "events.json");
  const std::vector<InputEvent> events = parse_events(list);
  REQUIRE(events.size() == 10);
  CHECK(events[0].type == EventType::mouse_down);
  CHECK(events[0].x == 640.0);
  CHECK(events[1].x == 650.5);
  CHECK(events[2].button == 1);
  CHECK(events[3].dy == -2.0);
  CHECK(events[4].key == "r");
  CHECK(events[4].ctrl);
  CHECK(events[5].name == "abc");
  CHECK(events[6].value == std::optional<bool>(false));
  CHECK_FALSE(events[7].value.has_value());
  CHECK(events[8].path == "x.json");
  CHECK(events[9].data.number() == 5.0);

  // Recording writes what replaying reads.
  const std::vector<InputEvent> again = parse_events(json::parse(json::dump(events_to_json(events))));
  REQUIRE(again.size() == events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    CHECK(again[i].frame == events[i].frame);
    CHECK(again[i].type == events[i].type);
    CHECK(again[i].x == events[i].x);
    CHECK(again[i].key == events[i].key);
    CHECK(again[i].name == events[i].name);
    CHECK(again[i].value == events[i].value);
  }
}

TEST_CASE("a bad replay entry is reported with its place in the list", "[gui][events]") {
  CHECK_THROWS_WITH(parse_events(json::parse(R"([{"frame": 1, "type": "drag"}])", "e.json")),
                    Catch::Contains("[0].type") && Catch::Contains("unknown event type 'drag'"));
  CHECK_THROWS_WITH(parse_events(json::parse(R"([{"frame": -1, "type": "key", "key": "r"}])", "e.json")),
                    Catch::Contains("frame number must be >= 0"));
  CHECK_THROWS_WITH(parse_events(json::parse(R"([{"frame": 1, "type": "key", "key": "hyper"}])", "e.json")),
                    Catch::Contains("unknown key 'hyper'"));
  CHECK_THROWS_WITH(parse_events(json::parse(R"([{"frame": 1, "type": "mouse_down", "x": 1, "y": 2, "button": 7}])", "e.json")),
                    Catch::Contains("button must be 0"));
  CHECK_THROWS_WITH(parse_events(json::parse(R"([{"frame": 1, "type": "mouse_move", "x": 1}])", "e.json")),
                    Catch::Contains("[0]") && Catch::Contains("missing key 'y'"));
}

TEST_CASE("key names map to GLFW codes and back", "[gui][events]") {
  for (const char* name : {"a", "z", "0", "9", "space", "escape", "enter", "f1", "f12", "left"}) {
    const int code = key_code(name);
    CHECK(code >= 0);
    CHECK(key_name(code) == name);
  }
  CHECK(key_code("f13") == -1);
  CHECK(key_code("") == -1);
}

TEST_CASE("the gui command line", "[gui][options]") {
  const std::vector<std::string_view> args = {"--scene", "s.json", "--size", "800x600", "--frames",
                                              "12", "--screenshot", "o.png", "--report-frame-times"};
  const GuiOptions o = parse_gui_options(args);
  CHECK(o.scene == std::optional<std::string>("s.json"));
  CHECK(o.width == 800);
  CHECK(o.height == 600);
  CHECK(o.frames == std::optional<int>(12));
  CHECK(o.screenshot == std::optional<std::string>("o.png"));
  CHECK(o.report_frame_times);
  const std::vector<std::string_view> bad_size = {"--size", "800"};
  CHECK_THROWS_WITH(parse_gui_options(bad_size), Catch::Contains("WxH"));
  const std::vector<std::string_view> bad_frames = {"--frames", "0"};
  CHECK_THROWS_WITH(parse_gui_options(bad_frames),
                    Catch::Contains("--frames: expected an integer in [1, 10000000], got '0'"));
  const std::vector<std::string_view> unknown = {"--fast"};
  CHECK_THROWS_WITH(parse_gui_options(unknown), Catch::Contains("unknown argument '--fast'"));
  const std::vector<std::string_view> missing = {"--scene"};
  CHECK_THROWS_WITH(parse_gui_options(missing), Catch::Contains("needs a value"));
}

TEST_CASE("paths into a scene file", "[gui][json]") {
  json::Value doc = json::parse(R"({"parameters": {"gaussians": [{"mean": [0, 0, 1]}, {"mean": [1, 0, 0]}]}})");
  const JsonPath p = parse_json_path("parameters.gaussians[1].mean");
  CHECK(p.text() == "parameters.gaussians[1].mean");
  CHECK(value_at(doc, p).numbers() == std::vector<double>{1, 0, 0});
  value_at(doc, p) = json::Value::Array{0.0, 1.0, 0.0};
  CHECK(doc["parameters"]["gaussians"].at(1)["mean"].numbers() == std::vector<double>{0, 1, 0});
  CHECK_THROWS_WITH(value_at(doc, parse_json_path("parameters.gaussians[2]")), Catch::Contains("gaussians"));
  CHECK_THROWS_WITH(value_at(doc, parse_json_path("parameters.sigma")), Catch::Contains("missing key 'sigma'"));
  CHECK_THROWS(parse_json_path("a[x]"));
  CHECK_THROWS(parse_json_path(""));
}

TEST_CASE("frame-time summary", "[gui]") {
  std::vector<double> t(10, 100.0);  // warm-up, left out
  for (int i = 1; i <= 100; ++i) t.push_back(i);
  const FrameTimeSummary s = summarise_frame_times(t, 10);
  CHECK(s.frames == 100);
  CHECK(s.mean_ms == Approx(50.5));
  CHECK(s.p95_ms == 95.0);
  CHECK(s.max_ms == 100.0);
}
