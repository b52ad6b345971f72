// The explorer driven end to end, for the window tests (test_gui_window.cpp, test_gui_data_mode.cpp):
// the riemlab binary under xvfb-run with replayed events, its screenshots read back, and a point's
// pixel in the view.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"
#include "engine/io/json.hpp"
#include "render/camera.hpp"
#include "tests/support/picture.hpp"
#include "tests/support/process.hpp"
#include "tests/support/reference.hpp"

namespace riemlab::gui_test {

namespace fs = std::filesystem;

constexpr int kWindowWidth = 1280, kWindowHeight = 800;
constexpr int kPanelWidth = 400;  // Explorer::panel_width(1280), on the right of the view
constexpr int kViewWidth = kWindowWidth - kPanelWidth, kViewHeight = kWindowHeight;

struct Run {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Runs `command`; its output is also kept in `log` for a look after a failure.
inline Run run(const std::string& command, const fs::path& log) {
  const test::ProcessRun p = test::run_process(command + " 2>&1");
  std::ofstream(log) << p.out;
  return {p.exit_code, p.out};
}

inline fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riemlab_gui_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void require_xvfb() {
  const int status = std::system("command -v xvfb-run > /dev/null 2>&1");
  if (status != 0) {
    FAIL("xvfb-run is not installed: the GUI tests need a virtual X server. Install the package "
         "xvfb (make test does: scripts/install-deps.sh)");
  }
}

// `riemlab gui ARGS` in a 1280x800 virtual screen.
inline Run gui(const std::string& args, const fs::path& dir) {
  require_xvfb();
  return run("xvfb-run -a -s \"-screen 0 1280x800x24\" " + quoted(RIEMLAB_BINARY) + " gui " + args,
             dir / "gui.log");
}

inline std::string scene(const std::string& name) {
  return quoted(test::source_path("assets/figures/" + name + ".json"));
}

inline void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

using test::Picture;
using test::read_png;

// Fraction of pixels that differ from the background colour (the top-left pixel).
inline double non_background_fraction(const Picture& p) {
  const unsigned char* bg = p.at(0, 0);
  std::size_t count = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const unsigned char* c = p.at(x, y);
      count += std::abs(c[0] - bg[0]) + std::abs(c[1] - bg[1]) + std::abs(c[2] - bg[2]) > 30;
    }
  return static_cast<double>(count) / (static_cast<double>(p.width) * p.height);
}

// Strongly red pixels (the panel's error text) in the panel, right of the view.
inline int red_pixels_in_panel(const Picture& p) {
  int n = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = kViewWidth; x < p.width; ++x) {
      const unsigned char* c = p.at(x, y);
      n += c[0] > 150 && c[1] < 90 && c[2] < 90;
    }
  return n;
}

inline json::Value read_json(const fs::path& path) { return json::parse_file(path.string()); }

inline Eigen::Vector2d window_pixel(const render::Camera& camera, const Eigen::Vector3d& x) {
  const auto p = camera.project(x, render::Viewport{kViewWidth, kViewHeight});
  REQUIRE(p);
  return *p;  // the view is the window's left part
}

// The camera of the figure's first panel as built (the scene file's camera, framed between the
// panel's headings and notes: scenes/figures/framing.hpp), which the explorer starts from.
inline render::Camera camera_of(const std::string& figure) {
  const json::Value config = figures::load_figure_config(figures::default_figure_dir(), figure);
  return figures::build_figure(*figures::find_figure(figure), config, figure + ".json").panels.at(0).camera;
}

inline std::string event(int frame, const std::string& type, const Eigen::Vector2d& at, int button = 0) {
  char text[160];
  std::snprintf(text, sizeof text, R"({"frame": %d, "type": "%s", "x": %.2f, "y": %.2f, "button": %d})",
                frame, type.c_str(), at.x(), at.y(), button);
  return text;
}


}  // namespace riemlab::gui_test
