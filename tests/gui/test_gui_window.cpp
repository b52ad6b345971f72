// The explorer end to end: the riemlab binary under xvfb-run (a virtual X server, llvmpipe),
// driven by replayed input events (docs/gui.md). These tests fail, never skip, when xvfb-run is
// missing: `make test` installs it (scripts/install-deps.sh).
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <Eigen/LU>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/camera_json.hpp"
#include "engine/io/json.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/learn/reproduce.hpp"
#include "tests/support/process.hpp"
#include "tests/gui/conditioned_curve.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
namespace fs = std::filesystem;

namespace {

constexpr int kWindowWidth = 1280, kWindowHeight = 800;
constexpr int kPanelWidth = 400;  // Explorer::panel_width(1280), on the right of the view
constexpr int kViewWidth = kWindowWidth - kPanelWidth, kViewHeight = kWindowHeight;

struct Run {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Runs `command`; its output is also kept in `log` for a look after a failure.
Run run(const std::string& command, const fs::path& log) {
  const test::ProcessRun p = test::run_process(command + " 2>&1");
  std::ofstream(log) << p.out;
  return {p.exit_code, p.out};
}

fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riemlab_gui_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void require_xvfb() {
  const int status = std::system("command -v xvfb-run > /dev/null 2>&1");
  if (status != 0) {
    FAIL("xvfb-run is not installed: the GUI tests need a virtual X server. Install the package "
         "xvfb (make test does: scripts/install-deps.sh)");
  }
}

// `riemlab gui ARGS` in a 1280x800 virtual screen.
Run gui(const std::string& args, const fs::path& dir) {
  require_xvfb();
  return run("xvfb-run -a -s \"-screen 0 1280x800x24\" " + quoted(RIEMLAB_BINARY) + " gui " + args,
             dir / "gui.log");
}

std::string scene(const std::string& name) {
  return quoted(test::source_path("assets/figures/" + name + ".json"));
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

Picture read_png(const fs::path& path) {
  Picture p;
  int channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &p.width, &p.height, &channels, 3);
  if (data == nullptr) FAIL("cannot read " << path << ": " << stbi_failure_reason());
  p.rgb.assign(data, data + static_cast<std::size_t>(p.width) * p.height * 3);
  stbi_image_free(data);
  return p;
}

// Fraction of pixels that differ from the background colour (the top-left pixel).
double non_background_fraction(const Picture& p) {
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
int red_pixels_in_panel(const Picture& p) {
  int n = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = kViewWidth; x < p.width; ++x) {
      const unsigned char* c = p.at(x, y);
      n += c[0] > 150 && c[1] < 90 && c[2] < 90;
    }
  return n;
}

json::Value read_json(const fs::path& path) { return json::parse_file(path.string()); }

Eigen::Vector2d window_pixel(const render::Camera& camera, const Eigen::Vector3d& x) {
  const auto p = camera.project(x, render::Viewport{kViewWidth, kViewHeight});
  REQUIRE(p);
  return *p;  // the view is the window's left part
}

// The camera of the figure's first panel as built (the scene file's camera, framed between the
// panel's headings and notes: scenes/figures/framing.hpp), which the explorer starts from.
render::Camera camera_of(const std::string& figure) {
  const json::Value config = figures::load_figure_config(figures::default_figure_dir(), figure);
  return figures::build_figure(*figures::find_figure(figure), config, figure + ".json").panels.at(0).camera;
}

std::string event(int frame, const std::string& type, const Eigen::Vector2d& at, int button = 0) {
  char text[160];
  std::snprintf(text, sizeof text, R"({"frame": %d, "type": "%s", "x": %.2f, "y": %.2f, "button": %d})",
                frame, type.c_str(), at.x(), at.y(), button);
  return text;
}

}  // namespace

TEST_CASE("without a display, riemlab gui says to use riemlab figures or xvfb-run", "[gui][window]") {
  const fs::path dir = work_dir("no_display");
  const Run r = run("env -u DISPLAY -u WAYLAND_DISPLAY " + quoted(RIEMLAB_BINARY) + " gui", dir / "log");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("no display"));
  CHECK_THAT(r.output, Catch::Contains("riemlab figures"));
  CHECK_THAT(r.output, Catch::Contains("xvfb-run"));
}

TEST_CASE("the window shows the figure as the headless renderer draws it", "[gui][window]") {
  const fs::path dir = work_dir("screenshot");
  const Run r = gui("--scene " + scene("fig3a") + " --frames 4 --screenshot " + quoted((dir / "view.png").string()) +
                        " --window-screenshot " + quoted((dir / "window.png").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const Picture view = read_png(dir / "view.png");
  REQUIRE(view.width == kViewWidth);
  REQUIRE(view.height == kViewHeight);
  CHECK(non_background_fraction(view) > 0.2);  // the sphere and its heatmap, not a blank image

  // The headless figure writer, two panels side by side: the left one is what the GUI shows.
  const Run headless = run(quoted(RIEMLAB_BINARY) + " figures --only fig3a --size " +
                               std::to_string(2 * kViewWidth) + "x" + std::to_string(kViewHeight) +
                               " --out " + quoted(dir.string()),
                           dir / "figures.log");
  INFO(headless.output);
  REQUIRE(headless.exit_code == 0);
  const Picture figure = read_png(dir / "fig3a.png");
  REQUIRE(figure.width == 2 * kViewWidth);
  double total = 0.0;
  std::size_t far_off = 0;
  for (int y = 0; y < kViewHeight; ++y)
    for (int x = 0; x < kViewWidth; ++x) {
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(view.at(x, y)[k] - figure.at(x, y)[k]));
      total += d;
      far_off += d > 24;
    }
  const double pixels = static_cast<double>(kViewWidth) * kViewHeight;
  CHECK(total / pixels < 1.0);        // mean largest-channel difference, out of 255
  CHECK(far_off / pixels < 0.002);    // and hardly any pixel visibly different

  // The window: the view on the left, the panel (not the scene's white) on the right.
  const Picture window = read_png(dir / "window.png");
  REQUIRE(window.width == kWindowWidth);
  CHECK(non_background_fraction(window) > 0.2);
}

TEST_CASE("a replayed drag moves the mean under the cursor", "[gui][window]") {
  const fs::path dir = work_dir("drag");
  const render::Camera camera = camera_of("fig3a");
  const json::Value config = json::parse_file(test::source_path("assets/figures/fig3a.json"));
  const Eigen::Vector3d mean = test::vec<3>(config["parameters"]["gaussians"].at(0)["mean"]).normalized();
  const Eigen::Vector3d other = test::vec<3>(config["parameters"]["gaussians"].at(1)["mean"]).normalized();
  const Eigen::Vector2d start = window_pixel(camera, mean);
  const Eigen::Vector2d step(-8.0, 6.0);  // left and down, 10 pixels per frame
  std::string events = "[" + event(2, "mouse_move", start) + ",\n" + event(3, "mouse_down", start);
  for (int k = 1; k <= 6; ++k) events += ",\n" + event(3 + k, "mouse_move", start + k * step);
  const Eigen::Vector2d end = start + 6 * step;
  events += ",\n" + event(10, "mouse_up", end) + "]";
  write_file(dir / "events.json", events);

  const Run r = gui("--scene " + scene("fig3a") + " --frames 14 --events " + quoted((dir / "events.json").string()) +
                        " --save-scene " + quoted((dir / "saved.json").string()) + " --state " +
                        quoted((dir / "state.json").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const json::Value saved = read_json(dir / "saved.json");
  const Eigen::Vector3d moved = test::vec<3>(saved["parameters"]["gaussians"].at(0)["mean"]).normalized();
  const Eigen::Vector3d kept = test::vec<3>(saved["parameters"]["gaussians"].at(1)["mean"]).normalized();
  // The mean now sits under the cursor where the drag ended; the other one did not move.
  CHECK((window_pixel(camera, moved) - end).norm() < 1.0);
  CHECK((moved - mean).norm() > 0.05);
  CHECK((kept - other).norm() < 1e-6);
  // It moved the way the cursor did: left on screen (against the camera's right) and down.
  CHECK((moved - mean).dot(camera.right()) < 0.0);
  CHECK((moved - mean).dot(camera.up()) < 0.0);
  // The live numbers follow: the figure was rebuilt from the moved mean; the camera did not orbit.
  const json::Value state = read_json(dir / "state.json");
  CHECK((test::vec<3>(state["numbers"]["gaussians"].at(0)["mean"]) - moved).norm() < 1e-5);
  CHECK(state["camera"]["azimuth_deg"].number() == Approx(camera.azimuth_deg));
  CHECK(state["numbers"]["product"]["report"]["converged"].as_bool());
}

TEST_CASE("the benchmarks' drags move the means they time", "[gui][window]") {
  // bench/app_benchmarks.sh times these frames as "dragging a mean": a drag that missed its handle
  // would orbit instead and time something else.
  struct Case {
    const char* figure;
    const char* events;
    std::vector<const char*> mean;  // where the mean is in the scene file
  };
  for (const Case& c : {Case{"fig3a", "bench/gui_drag_events.json", {"gaussians", "0", "mean"}},
                        Case{"fig9", "bench/gui_fig9_drag_events.json", {"joint", "mean", "x"}}}) {
    const fs::path dir = work_dir(std::string("bench_drag_") + c.figure);
    const Run r = gui("--scene " + scene(c.figure) + " --frames 140 --events " +
                          quoted(test::source_path(c.events)) + " --save-scene " +
                          quoted((dir / "saved.json").string()),
                      dir);
    INFO(c.figure << ": " << r.output);
    REQUIRE(r.exit_code == 0);
    const auto mean_in = [&](json::Value v) {
      v = v["parameters"];
      for (const char* step : c.mean) v = std::isdigit(step[0]) ? v.at(std::stoul(step)) : v[step];
      return test::vec<3>(v).normalized();
    };
    const Eigen::Vector3d before =
        mean_in(json::parse_file(test::source_path(std::string("assets/figures/") + c.figure + ".json")));
    const Eigen::Vector3d after = mean_in(read_json(dir / "saved.json"));
    CHECK((after - before).norm() > 0.2);
  }
}

TEST_CASE("dragging the background orbits, the wheel zooms, R resets the view", "[gui][window]") {
  const fs::path dir = work_dir("orbit");
  const render::Camera camera = camera_of("fig3a");
  const Eigen::Vector2d corner(40.0, 60.0);  // off the sphere
  std::string events = "[" + event(2, "mouse_down", corner);
  for (int k = 1; k <= 5; ++k) events += ",\n" + event(2 + k, "mouse_move", corner + Eigen::Vector2d(20.0 * k, 0.0));
  events += ",\n" + event(8, "mouse_up", corner + Eigen::Vector2d(100.0, 0.0)) +
            R"(, {"frame": 9, "type": "scroll", "x": 800, "y": 400, "dy": 2}])";
  write_file(dir / "events.json", events);
  const Run r = gui("--scene " + scene("fig3a") + " --frames 12 --events " + quoted((dir / "events.json").string()) +
                        " --state " + quoted((dir / "state.json").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const json::Value state = read_json(dir / "state.json");
  CHECK(state["camera"]["azimuth_deg"].number() == Approx(camera.azimuth_deg - 100.0 * 0.35));
  CHECK(state["camera"]["distance"].number() == Approx(camera.distance * 0.81));

  write_file(dir / "reset.json", events.substr(0, events.size() - 1) + R"(, {"frame": 10, "type": "key", "key": "r"}])");
  const Run reset = gui("--scene " + scene("fig3a") + " --frames 12 --events " + quoted((dir / "reset.json").string()) +
                            " --state " + quoted((dir / "state2.json").string()),
                        dir);
  REQUIRE(reset.exit_code == 0);
  const json::Value after = read_json(dir / "state2.json");
  CHECK(after["camera"]["azimuth_deg"].number() == Approx(camera.azimuth_deg));
  CHECK(after["camera"]["distance"].number() == Approx(camera.distance));
}

TEST_CASE("toggling parallel transport changes the conditioned curve", "[gui][window]") {
  const fs::path dir = work_dir("transport");
  const auto conditioned = [&](const std::string& events, const std::string& name) {
    write_file(dir / (name + ".events.json"), events);
    const Run r = gui("--scene " + scene("fig9") + " --frames 6 --events " +
                          quoted((dir / (name + ".events.json")).string()) + " --state " +
                          quoted((dir / (name + ".json")).string()) + " --screenshot " +
                          quoted((dir / (name + ".png")).string()),
                      dir);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return read_json(dir / (name + ".json"))["numbers"]["explorer_conditioning"];
  };
  const json::Value with = conditioned("[]", "with");
  const json::Value without =
      conditioned(R"([{"frame": 2, "type": "toggle", "name": "parallel_transport"}])", "without");
  CHECK(with["parallel_transport"].as_bool());
  CHECK_FALSE(without["parallel_transport"].as_bool());
  REQUIRE(with["curve"].size() == without["curve"].size());
  CHECK(test::largest_mean_gap(with["curve"], without["curve"]) > 1e-3);
  // And the picture changed with it.
  const Picture a = read_png(dir / "with.png"), b = read_png(dir / "without.png");
  REQUIRE(a.rgb.size() == b.rgb.size());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) changed += a.rgb[i] != b.rgb[i];
  CHECK(changed > 500);
  // The key T does the same.
  const json::Value by_key = conditioned(R"([{"frame": 2, "type": "key", "key": "t"}])", "key");
  CHECK_FALSE(by_key["parallel_transport"].as_bool());
}

TEST_CASE("a malformed scene opened from the GUI shows an error and keeps the current scene", "[gui][window]") {
  const fs::path dir = work_dir("malformed");
  write_file(dir / "bad.json", R"({"kind": "figure", "figure": "fig3a", "parameters": {)");
  write_file(dir / "events.json", R"([{"frame": 2, "type": "command", "name": "open", "path": ")" +
                                      (dir / "bad.json").string() + R"("}])");
  const Run r = gui("--scene " + scene("fig3a") + " --frames 6 --events " + quoted((dir / "events.json").string()) +
                        " --state " + quoted((dir / "state.json").string()) + " --window-screenshot " +
                        quoted((dir / "window.png").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);  // no crash
  const json::Value state = read_json(dir / "state.json");
  CHECK_THAT(state["error"].string(), Catch::Contains("could not open") && Catch::Contains("bad.json") &&
                                          Catch::Contains("kept"));
  CHECK_THAT(state["source"].string(), Catch::EndsWith("fig3a.json"));
  CHECK(state["numbers"]["product"]["report"]["converged"].as_bool());
  // The message is on screen, in red, in the panel.
  const Picture window = read_png(dir / "window.png");
  CHECK(red_pixels_in_panel(window) > 40);

  // Without the bad file there is no red in the panel: the count above is the error's.
  const Run clean = gui("--scene " + scene("fig3a") + " --frames 6 --window-screenshot " +
                            quoted((dir / "clean.png").string()),
                        dir);
  REQUIRE(clean.exit_code == 0);
  CHECK(red_pixels_in_panel(read_png(dir / "clean.png")) < 5);

  // A scene of an unknown figure, and a missing file: also reported, also kept.
  write_file(dir / "unknown.json", R"({"kind": "figure", "figure": "fig42", "parameters": {}})");
  write_file(dir / "events2.json", R"([{"frame": 2, "type": "command", "name": "open", "path": ")" +
                                       (dir / "unknown.json").string() + R"("}, {"frame": 3, "type": "command", "name": "open", "path": "/nonexistent/x.json"}])");
  const Run twice = gui("--scene " + scene("fig3a") + " --frames 6 --events " + quoted((dir / "events2.json").string()) +
                            " --state " + quoted((dir / "state2.json").string()),
                        dir);
  REQUIRE(twice.exit_code == 0);
  const json::Value state2 = read_json(dir / "state2.json");
  CHECK_THAT(state2["error"].string(), Catch::Contains("/nonexistent/x.json"));
  CHECK_THAT(state2["source"].string(), Catch::EndsWith("fig3a.json"));
}

TEST_CASE("degenerate covariance edits are clamped or reported, never a crash", "[gui][window]") {
  const fs::path dir = work_dir("degenerate");
  const json::Value config = json::parse_file(test::source_path("assets/figures/fig3a.json"));
  // A standard deviation of zero through the ellipse form: clamped.
  write_file(dir / "clamp.json", R"([{"frame": 2, "type": "edit", "path": "parameters.gaussians[0].covariance",
                                      "value": {"sigma1": 0, "sigma2": 0.25, "angle": 0}}])");
  const Run r = gui("--scene " + scene("fig3a") + " --frames 5 --events " + quoted((dir / "clamp.json").string()) +
                        " --state " + quoted((dir / "state.json").string()) + " --save-scene " +
                        quoted((dir / "saved.json").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(read_json(dir / "state.json")["status"].string(), Catch::Contains("clamped"));
  const Eigen::Matrix2d c = test::mat<2>(read_json(dir / "saved.json")["parameters"]["gaussians"].at(0)["covariance"]);
  CHECK(c.determinant() > 0.0);

  // A singular matrix written directly: reported, and the last good covariance kept.
  write_file(dir / "zero.json", R"([{"frame": 2, "type": "edit", "path": "parameters.gaussians[0].covariance",
                                     "value": [[0, 0], [0, 0]]}])");
  const Run z = gui("--scene " + scene("fig3a") + " --frames 5 --events " + quoted((dir / "zero.json").string()) +
                        " --state " + quoted((dir / "state2.json").string()) + " --save-scene " +
                        quoted((dir / "saved2.json").string()),
                    dir);
  INFO(z.output);
  REQUIRE(z.exit_code == 0);
  CHECK_THAT(read_json(dir / "state2.json")["error"].string(), Catch::Contains("edit not applied"));
  CHECK(read_json(dir / "saved2.json")["parameters"]["gaussians"].at(0)["covariance"] ==
        config["parameters"]["gaussians"].at(0)["covariance"]);
}

TEST_CASE("teaching mode steps Gauss-Newton one iteration per key press", "[gui][window]") {
  const fs::path dir = work_dir("teaching");
  std::string events = "[";
  for (int k = 0; k < 8; ++k) events += std::string(k ? "," : "") + R"({"frame": )" + std::to_string(2 + 2 * k) + R"(, "type": "key", "key": "n"})";
  write_file(dir / "events.json", events + "]");
  const Run r = gui("--scene " + scene("fig3a") + " --frames 20 --events " + quoted((dir / "events.json").string()) +
                        " --state " + quoted((dir / "state.json").string()) + " --screenshot " +
                        quoted((dir / "view.png").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const json::Value state = read_json(dir / "state.json");
  const json::Value& steps = state["teaching"]["steps"];
  REQUIRE(steps.size() == 8);
  CHECK(state["teaching"]["on"].as_bool());
  CHECK(steps.at(0)["norm"].number() > steps.at(1)["norm"].number());
  CHECK(steps.at(7)["norm"].number() < 1e-10);
  const Eigen::Vector3d last = test::vec<3>(steps.at(7)["to"]);
  CHECK((last - test::vec<3>(state["numbers"]["product"]["mean"])).norm() < 1e-9);
}

TEST_CASE("a malformed event list is refused with its place named", "[gui][window]") {
  const fs::path dir = work_dir("bad_events");
  write_file(dir / "events.json", R"([{"frame": 1, "type": "teleport"}])");
  const Run r = gui("--scene " + scene("fig3a") + " --frames 3 --events " + quoted((dir / "events.json").string()), dir);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("[0].type") && Catch::Contains("teleport"));
}

TEST_CASE("a screenshot asked for during a session that cannot be written fails the exit status", "[gui][window]") {
  const fs::path dir = work_dir("failed_screenshot");
  const fs::path missing = dir / "no_such_folder" / "step.png";
  write_file(dir / "events.json",
             R"([{"frame": 1, "type": "command", "name": "screenshot", "path": ")" + missing.string() +
                 R"("}, {"frame": 2, "type": "command", "name": "window_screenshot", "path": ")" +
                 (dir / "window.png").string() + R"("}])");
  const Run r = gui("--scene " + scene("fig3a") + " --frames 4 --events " + quoted((dir / "events.json").string()) +
                        " --state " + quoted((dir / "state.json").string()),
                    dir);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("could not write the screenshot") && Catch::Contains("no_such_folder"));
  // The session went on: the later screenshot and the exit files are written.
  CHECK(fs::exists(dir / "window.png"));
  REQUIRE(fs::exists(dir / "state.json"));
  CHECK_THAT(read_json(dir / "state.json")["error"].as_string(), Catch::Contains("could not write the screenshot"));
}

// The data mode (docs/gui.md, "Your data") on the bundled reach demonstrations.
namespace {

std::string reach(const char* name) { return quoted(test::source_path(std::string("assets/demos/") + name)); }

// The model's GMR at input t (eqs. (19)-(25)) as the engine computes it: the output's mean.
Eigen::VectorXd engine_gmr(const fs::path& model_file, double t) {
  const learn::Model model = learn::read_model(model_file.string());
  const int inputs[] = {0};
  return learn::reproduce(model, inputs, Eigen::MatrixXd::Constant(1, 1, t), {}).means.col(0);
}

}  // namespace

TEST_CASE("the data mode refits with another K, conditions on the input and saves the model", "[gui][window][data]") {
  const fs::path dir = work_dir("data_mode");
  write_file(dir / "events.json", R"([{"frame": 2, "type": "edit", "path": "condition_at", "value": 0.25},
                                      {"frame": 3, "type": "edit", "path": "components", "value": 5}])");
  const Run r = gui("--data " + reach("reach.csv") + " --components 3 --frames 8 --events " +
                        quoted((dir / "events.json").string()) + " --state " + quoted((dir / "state.json").string()) +
                        " --save-model " + quoted((dir / "model.json").string()) + " --window-screenshot " +
                        quoted((dir / "window.png").string()),
                    dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const json::Value n = read_json(dir / "state.json")["numbers"];
  CHECK(n["mode"].string() == "data");
  CHECK(n["manifold"].string() == "R1xR3xS3");
  REQUIRE(n["components"].size() == 1);
  CHECK(n["components"].at(0).integer() == 5);  // refitted
  CHECK_FALSE(n["fitting"].as_bool());
  CHECK(n["panels"].size() == 2);
  CHECK(n["condition_at"].number() == Approx(0.25));
  // The saved model is the one shown, and the conditioned point is the engine's GMR of it.
  const learn::Model saved = learn::read_model((dir / "model.json").string());
  CHECK(saved.gmm().size() == 5);
  const Eigen::VectorXd expected = engine_gmr(dir / "model.json", 0.25);
  const std::vector<double> shown = n["conditioned"]["mean"].numbers(7);
  for (int i = 0; i < 7; ++i) CHECK(shown[static_cast<std::size_t>(i)] == Approx(expected[i]).margin(1e-9));
  // The window shows the panel and the controls.
  const Picture p = read_png(dir / "window.png");
  CHECK(p.width == kWindowWidth);
  CHECK(non_background_fraction(p) > 0.05);
  CHECK(red_pixels_in_panel(p) == 0);  // no error shown
}

TEST_CASE("the data mode moves a TP-GMM's new end frame and the reproduction follows", "[gui][window][data]") {
  const fs::path dir = work_dir("data_frames");
  const auto conditioned_at_end = [&](const std::string& events, const std::string& name) {
    write_file(dir / (name + ".events.json"), events);
    const Run r = gui("--data " + reach("reach.csv") + " --frames " + reach("reach_frames.json") +
                          " --components 3 --frames 6 --events " + quoted((dir / (name + ".events.json")).string()) +
                          " --state " + quoted((dir / (name + ".json")).string()),
                      dir);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const json::Value n = read_json(dir / (name + ".json"))["numbers"];
    CHECK(n["task_parameterized"].as_bool());
    return n;
  };
  const std::string at_end = R"({"frame": 1, "type": "edit", "path": "condition_at", "value": 1.0})";
  const json::Value before = conditioned_at_end("[" + at_end + "]", "before");
  REQUIRE(before["new_frames"].size() == 2);
  std::vector<double> end = before["new_frames"].at(1).numbers(8);
  end[1] += 0.1;  // the end frame's origin 10 cm along x
  json::Value b = json::Value::Array{};
  for (double v : end) b.push_back(v);
  const json::Value after = conditioned_at_end(
      "[" + at_end + R"(, {"frame": 2, "type": "edit", "path": "frames[1].b", "value": )" + json::dump(b) + "}]", "after");
  const std::vector<double> p0 = before["conditioned"]["mean"].numbers(7), p1 = after["conditioned"]["mean"].numbers(7);
  CHECK(p1[0] - p0[0] == Approx(0.1).margin(0.03));  // the reach ends at the moved frame
  CHECK(std::abs(p1[1] - p0[1]) < 0.03);
}

TEST_CASE("the data mode refuses a model on another manifold than the data, naming both", "[gui][window][data]") {
  const fs::path dir = work_dir("data_mismatch");
  write_file(dir / "s2.csv", "# manifold: R1xS2\ndemo,t,x,y,z\nd1,0,1,0,0\nd1,1,0,1,0\n");
  const Run r = gui("--data " + quoted((dir / "s2.csv").string()) + " --model " + reach("reach_frames.json") + " --frames 2", dir);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("reach_frames.json"));
  const Run fit = run(quoted(RIEMLAB_BINARY) + " fit " + reach("reach.csv") + " --components 2 --quiet -o " +
                          quoted((dir / "reach_model.json").string()),
                      dir / "fit.log");
  REQUIRE(fit.exit_code == 0);
  const Run mismatch = gui("--data " + quoted((dir / "s2.csv").string()) + " --model " +
                               quoted((dir / "reach_model.json").string()) + " --frames 2",
                           dir);
  CHECK(mismatch.exit_code == 1);
  CHECK_THAT(mismatch.output, Catch::Contains("R1xR3xS3") && Catch::Contains("R1xS2"));
  const Run no_data = gui("--model " + quoted((dir / "reach_model.json").string()), dir);
  CHECK(no_data.exit_code == 2);
  CHECK_THAT(no_data.output, Catch::Contains("--data"));
}

TEST_CASE("the data mode drags a TP-GMM's end frame by its origin in the orientation panel", "[gui][window][data]") {
  const fs::path dir = work_dir("data_drag");
  const std::string setup = R"({"frame": 1, "type": "edit", "path": "panel", "value": 1},
                               {"frame": 1, "type": "edit", "path": "condition_at", "value": 1.0})";
  const auto session = [&](const std::string& events, const std::string& name, int frames) {
    write_file(dir / (name + ".events.json"), "[" + setup + events + "]");
    const Run r = gui("--data " + reach("reach.csv") + " --frames " + reach("reach_frames.json") + " --components 3 --frames " +
                          std::to_string(frames) + " --events " + quoted((dir / (name + ".events.json")).string()) +
                          " --state " + quoted((dir / (name + ".json")).string()),
                      dir);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return read_json(dir / (name + ".json"));
  };
  const json::Value before = session("", "before", 4);
  const render::Camera camera = scenes::camera_from_json(before["camera"]);
  const std::vector<double> end_frame = before["numbers"]["new_frames"].at(1).numbers(8);
  const Eigen::Vector3d origin(end_frame[1], end_frame[2], end_frame[3]);
  const Eigen::Vector2d start = window_pixel(camera, origin), step(10.0, 0.0);
  std::string events = ",\n" + event(3, "mouse_move", start) + ",\n" + event(4, "mouse_down", start);
  for (int k = 1; k <= 5; ++k) events += ",\n" + event(4 + k, "mouse_move", start + k * step);
  events += ",\n" + event(10, "mouse_up", start + 5 * step);
  const json::Value after = session(events, "after", 13);

  const std::vector<double> moved = after["numbers"]["new_frames"].at(1).numbers(8);
  const Eigen::Vector3d to(moved[1], moved[2], moved[3]);
  CHECK((to - origin).norm() > 0.02);
  CHECK((to - origin).dot(camera.right()) > 0.9 * (to - origin).norm());  // right, as the cursor went
  CHECK((window_pixel(camera, to) - (start + 5 * step)).norm() < 2.0);    // under the cursor
  const std::vector<double> start_frame = after["numbers"]["new_frames"].at(0).numbers(8);
  const std::vector<double> start_before = before["numbers"]["new_frames"].at(0).numbers(8);
  CHECK(start_frame == start_before);
  // The reproduction's end followed the frame.
  const std::vector<double> p0 = before["numbers"]["conditioned"]["mean"].numbers(7);
  const std::vector<double> p1 = after["numbers"]["conditioned"]["mean"].numbers(7);
  const Eigen::Vector3d shift(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
  CHECK((shift - (to - origin)).norm() < 0.3 * (to - origin).norm());
}
