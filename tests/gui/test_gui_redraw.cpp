// The explorer redraws only what changed (gui_app.cpp): driven under xvfb-run, an explorer with no
// input draws its first frames and then nothing; an orbit redraws every frame of the drag; a
// screenshot at the end is still the figure. Counts of frames, never times.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/support/process.hpp"
#include "tests/support/reference.hpp"

namespace fs = std::filesystem;

namespace {

struct Drawn {
  int frames = -1, drawn = -1;
  std::string output;
};

// Runs the explorer on fig3a for `frames` frames with `events` (a JSON array) and reads the
// "N frames, K drawn" line of --report-frame-times.
Drawn run_gui(const std::string& name, int frames, const std::string& events) {
  REQUIRE(std::system("command -v xvfb-run > /dev/null 2>&1") == 0);
  const fs::path dir = fs::temp_directory_path() / ("riemlab_gui_redraw_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "events.json") << events;
  const std::string command =
      "xvfb-run -a -s \"-screen 0 1280x800x24\" '" + std::string(RIEMLAB_BINARY) +
      "' gui --scene '" + riemlab::test::source_path("assets/figures/fig3a.json") +
      "' --frames " + std::to_string(frames) + " --events '" + (dir / "events.json").string() +
      "' --screenshot '" + (dir / "view.png").string() + "' --report-frame-times 2>&1";
  const riemlab::test::ProcessRun p = riemlab::test::run_process(command);
  Drawn d;
  d.output = p.out;
  REQUIRE(p.exit_code == 0);
  std::smatch m;
  const std::regex counts("riemlab gui: ([0-9]+) frames, ([0-9]+) drawn");
  REQUIRE(std::regex_search(p.out, m, counts));
  d.frames = std::stoi(m[1]);
  d.drawn = std::stoi(m[2]);
  CHECK(fs::file_size(dir / "view.png") > 1000);
  return d;
}

}  // namespace

TEST_CASE("without input the explorer stops drawing", "[gui][window]") {
  const Drawn d = run_gui("idle", 80, "[]");
  INFO(d.output);
  CHECK(d.frames == 80);
  CHECK(d.drawn >= 1);
  CHECK(d.drawn <= 6);  // the first frames, while ImGui lays the panel out
}

TEST_CASE("an orbit redraws every frame of the drag, and only those", "[gui][window]") {
  std::string events = R"([{"frame": 30, "type": "mouse_down", "x": 40, "y": 60, "button": 0})";
  for (int k = 1; k <= 20; ++k)
    events += R"(, {"frame": )" + std::to_string(30 + k) + R"(, "type": "mouse_move", "x": )" +
              std::to_string(40 + 5 * k) + R"(, "y": 60})";
  events += R"(, {"frame": 51, "type": "mouse_up", "x": 140, "y": 60, "button": 0}])";
  const Drawn d = run_gui("orbit", 90, events);
  INFO(d.output);
  const Drawn idle = run_gui("idle2", 90, "[]");
  CHECK(d.drawn >= idle.drawn + 20);  // every move of the camera
  CHECK(d.drawn <= idle.drawn + 20 + 8);  // and a few settling frames, not all 90
}
