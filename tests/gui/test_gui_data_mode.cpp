// The explorer's data mode end to end (docs/gui.md, "Your data"): the riemlab binary under
// xvfb-run on the bundled reach demonstrations, driven by replayed input events.
#include <catch2/catch.hpp>

#include <string>

#include "engine/learn/model_file.hpp"
#include "engine/learn/reproduce.hpp"
#include "scenes/camera_json.hpp"
#include "tests/gui/gui_window_driver.hpp"

using namespace riemlab;
using namespace riemlab::gui_test;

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
