// The explorer end to end on the paper's figures: the riemlab binary under xvfb-run (a virtual X
// server, llvmpipe), driven by replayed input events (docs/gui.md); the data mode is in
// test_gui_data_mode.cpp. These tests fail, never skip, when xvfb-run is missing: `make test`
// installs it (scripts/install-deps.sh).
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <cctype>
#include <cmath>
#include <string>

#include "scenes/camera_json.hpp"
#include "tests/gui/conditioned_curve.hpp"
#include "tests/gui/gui_window_driver.hpp"

using namespace riemlab;
using namespace riemlab::gui_test;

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
