// GUI event lists within limits (issue 11): every number bounded (app/gui/input_event.hpp,
// docs/scene-format.md "Limits"), unknown members rejected, key names read without overflow, and
// errors of a file that name the file.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/gui/input_event.hpp"

using namespace riemlab;
using namespace riemlab::gui;
using Catch::Matchers::Contains;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_events(json::parse(text, "e.json"));
  } catch (const json::TypeError& e) {
    return e.what();
  }
  FAIL("the list parsed: " << text);
  return "";
}

}  // namespace

TEST_CASE("event lists are bounded", "[gui][events][limits]") {
  std::string many = "[";
  for (int i = 0; i <= kMaxReplayEvents; ++i) many += std::string(i ? "," : "") + R"({"frame": 1, "type": "key", "key": "r"})";
  CHECK_THAT(error_of(many + "]"), Contains("1001 events, at most 1000"));
  CHECK_THAT(error_of(R"([{"frame": 10000001, "type": "key", "key": "r"}])"),
             Contains("[0].frame: a frame number must be >= 0 and at most 10000000 (got 10000001)"));
  CHECK_THAT(error_of(R"([{"frame": 1, "type": "mouse_down", "x": -1e6, "y": 0}])"),
             Contains("[0].x: a window coordinate -1e+06 is beyond +-100000"));
  CHECK_THAT(error_of(R"([{"frame": 1, "type": "key", "key": "r", "y": 1e300}])"), Contains("[0].y"));
  CHECK_THAT(error_of(R"([{"frame": 1, "type": "scroll", "x": 0, "y": 0, "dx": 101}])"),
             Contains("[0].dx: a scroll of 101 is beyond +-100"));
  CHECK_THAT(error_of(R"([{"frame": 1, "type": "text", "text": ")" + std::string(5000, 'a') + R"("}])"),
             Contains("[0].text: a text of 5000 bytes, at most 4096"));
  CHECK_NOTHROW(parse_events(json::parse(R"([{"frame": 10000000, "type": "scroll", "x": 100000, "y": -100000, "dy": -100}])")));
}

TEST_CASE("an unknown member of an event is an error naming the members allowed", "[gui][events]") {
  CHECK_THAT(error_of(R"([{"frame": 1, "type": "mouse_move", "x": 1, "y": 2, "buton": 1}])"),
             Contains("[0]: unknown member 'buton' for a mouse_move event (allowed: frame, type, x, y, shift, ctrl, button)"));
  CHECK_THAT(error_of(R"([{"frame": 1, "type": "toggle", "name": "t", "valeu": true}])"),
             Contains("allowed: frame, type, x, y, shift, ctrl, name, value"));
  CHECK_THAT(error_of(R"([3])"), Contains("[0]: expected an event object"));
}

TEST_CASE("function-key names are read without overflow", "[gui][events]") {
  CHECK(key_code("f1") >= 0);
  CHECK(key_code("f12") >= 0);
  CHECK(key_code("f13") == -1);
  CHECK(key_code("f012") == -1);
  CHECK(key_code("f99999999999") == -1);  // summed into an int, it overflowed
  CHECK(key_code(std::string(100, '9').insert(0, "f")) == -1);
}

TEST_CASE("errors of an events file name the file", "[gui][events]") {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("riemlab_events_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << R"([{"frame": 1, "type": "key", "key": "r"}, {"frame": 2, "type": "drag"}])";
  CHECK_THROWS_WITH(read_event_file(file.string()),
                    Contains(file.string() + ": [1].type: unknown event type 'drag'"));
  std::filesystem::remove(file);
}
