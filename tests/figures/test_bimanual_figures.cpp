// The bimanual figures (Sec. IV: Figs. 6, 7, 8a, 8b): what their captions claim, checked on the
// drawn picture and on the numbers written beside it, against the engine run independently here.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/bimanual/crossval.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;
using riemlab::test::mat;
using riemlab::test::to_matrix;
using riemlab::test::vec;

namespace {

const std::vector<std::string> kBimanualFigures = {"fig6", "fig7", "fig8a", "fig8b"};

const std::vector<bimanual::Demonstration>& demonstrations() {
  static const auto demos = bimanual::read_pouring_csv(bimanual::bundled_pouring_csv_path());
  return demos;
}

Eigen::Vector4f colour(const Eigen::Vector3d& rgb) {
  return Eigen::Vector4f(static_cast<float>(rgb.x()), static_cast<float>(rgb.y()),
                         static_cast<float>(rgb.z()), 1.0f);
}

// The pixel of a canvas point (design pixels) of panel 0.
Eigen::Vector2d canvas_pixel(const Rendered& r, double x, double y) {
  static const Canvas canvas;
  return project(r, 0, canvas.at(x, y));
}

// The figure built from its scene file with some parameters replaced (re-parsed, so that every
// value carries its JSON path for error messages).
Figure build_with(const std::string& name, const std::vector<std::pair<std::string, json::Value>>& changes) {
  json::Value config = load_figure_config(default_figure_dir(), name);
  for (const auto& [key, value] : changes) config["parameters"].set(key, value);
  config = json::parse(json::dump(config), name + ".json");
  return build_figure(*find_figure(name), config, name + ".json");
}

std::string build_error(const std::string& name, const std::vector<std::pair<std::string, json::Value>>& changes) {
  try {
    build_with(name, changes);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("bimanual figures are drawn: not blank, not clipped, numbers present", "[figures][bimanual]") {
  for (const std::string& name : kBimanualFigures) {
    INFO(name);
    const Rendered& r = rendered(name);
    CHECK(r.figure.name == name);
    CHECK(r.figure.numbers["figure"].string() == name);
    CHECK(!r.figure.numbers["caption"].string().empty());
    CHECK(find_figure(name) != nullptr);
    CHECK(drawn_share(r.image) > 0.02);
    CHECK(distinct_colours(r.image) > 100);
    CHECK(drawn_on_border(r.image, 2) == 0);
  }
}

TEST_CASE("fig7: the box is the cross-validation's, over 495 splits", "[figures][bimanual]") {
  const Rendered& r = rendered("fig7");
  const json::Value& n = r.figure.numbers;
  const bimanual::CrossvalResult expected = bimanual::run_crossval(demonstrations());
  const json::Value& box = n["crossval"]["box"];
  CHECK(expected.splits.size() == 495);
  CHECK(n["crossval"]["splits"].size() == 495);
  CHECK(n["crossval"]["errors"].size() == 495);
  CHECK(box["count"].integer() == 495);
  CHECK(box["median"].number() == Approx(expected.box.median).margin(1e-12));
  CHECK(box["lower_quartile"].number() == Approx(expected.box.lower_quartile).margin(1e-12));
  CHECK(box["upper_quartile"].number() == Approx(expected.box.upper_quartile).margin(1e-12));
  CHECK(box["upper_whisker"].number() == Approx(expected.box.upper_whisker).margin(1e-12));
  CHECK(box["outliers"].size() == expected.box.outliers.size());
  // The paper: a median of about 0.15 rad.
  CHECK(box["median"].number() > 0.1);
  CHECK(box["median"].number() < 0.2);

  // Drawn where the numbers say: the red median line at the box's centre, the box's fill between
  // the quartiles and not beyond them.
  const json::Value& layout = n["layout_design_pixels"];
  const std::vector<double> plot = layout["plot_left_top_right_bottom"].numbers(4);
  const double lo = n["y_axis_rad"]["low"].number(), hi = n["y_axis_rad"]["high"].number();
  const auto py = [&](double v) { return plot[3] - (v - lo) / (hi - lo) * (plot[3] - plot[1]); };
  const double x = layout["box_x"].number(), inner = x + 0.5 * layout["box_half_width"].number();
  const Eigen::Vector4f fill = colour(vec<3>(layout["box_fill_colour"]));
  CHECK(nearest_colour_distance(r.image, canvas_pixel(r, x, py(expected.box.median)), palette::red, 1) < 50);
  const double q1 = py(expected.box.lower_quartile), q3 = py(expected.box.upper_quartile), m = py(expected.box.median);
  // Inside the box, half way between the median and each quartile where there is room for it (the
  // median line is 5 and the box's edges 3 design pixels wide), the fill; outside it, none.
  for (const double edge : {q1, q3})
    if (std::abs(edge - m) > 16) CHECK(nearest_colour_distance(r.image, canvas_pixel(r, inner, 0.5 * (edge + m)), fill, 0) < 12);
  CHECK(std::max(std::abs(q1 - m), std::abs(q3 - m)) > 16);
  CHECK(nearest_colour_distance(r.image, canvas_pixel(r, inner, q1 + 14), fill, 0) > 12);
  CHECK(nearest_colour_distance(r.image, canvas_pixel(r, inner, q3 - 14), fill, 0) > 12);
}

TEST_CASE("fig8b: a 12x12 correlation matrix, drawn cell by cell, reproduction blocks outlined",
          "[figures][bimanual]") {
  const Rendered& r = rendered("fig8b");
  const json::Value& n = r.figure.numbers;
  const Eigen::MatrixXd rho = to_matrix(n["correlation"]);
  REQUIRE(rho.rows() == 12);
  REQUIRE(rho.cols() == 12);
  CHECK((rho - rho.transpose()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((rho.diagonal().array() - 1.0).abs().maxCoeff() < 1e-12);
  CHECK(rho.cwiseAbs().maxCoeff() <= 1.0 + 1e-12);
  // The engine's, fitted here to every demonstration.
  const bimanual::PoseModelSummary s =
      bimanual::summarize_pose_model(bimanual::fit_pose_model(demonstrations()).gaussian);
  CHECK((rho - s.correlation).cwiseAbs().maxCoeff() < 1e-9);

  // The blocks: x_L, omega_L, x_R, omega_R at 0, 3, 6, 9; outlined: omega_R against the inputs
  // (rows 9-11 x columns 0-8) and the transposed rectangle, as P(q_R | x_R, q_L, x_L) uses.
  const std::vector<std::string> names = {"x_L", "omega_L", "x_R", "omega_R"};
  REQUIRE(n["blocks"].size() == 4);
  for (std::size_t b = 0; b < 4; ++b) {
    CHECK(n["blocks"].at(b)["name"].string() == names[b]);
    CHECK(n["blocks"].at(b)["offset"].integer() == 3 * static_cast<int>(b));
  }
  const json::Value& rects = n["reproduction_blocks"];
  REQUIRE(rects.size() == 2);
  CHECK(std::vector<int>{rects.at(0)["row"].integer(), rects.at(0)["rows"].integer(), rects.at(0)["col"].integer(),
                         rects.at(0)["cols"].integer()} == std::vector<int>{9, 3, 0, 9});
  CHECK(std::vector<int>{rects.at(1)["row"].integer(), rects.at(1)["rows"].integer(), rects.at(1)["col"].integer(),
                         rects.at(1)["cols"].integer()} == std::vector<int>{0, 9, 9, 3});

  // Every cell shows its coefficient's colour (sampled away from the printed value and lines).
  const double left = n["layout_design_pixels"]["left"].number(), top = n["layout_design_pixels"]["top"].number();
  const double cell = n["layout_design_pixels"]["cell"].number();
  int wrong = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      const Eigen::Vector4f rgb = style::diverging(rho(i, j));
      const Eigen::Vector2d at = canvas_pixel(r, left + (j + 0.14) * cell, top + (i + 0.14) * cell);
      wrong += nearest_colour_distance(r.image, at, rgb, 0) > 12;
    }
  CHECK(wrong == 0);
  // The outlines are drawn along the rectangles' edges.
  const Eigen::Vector4f outline = colour(vec<3>(n["outline_colour"]));
  for (const json::Value& q : rects.as_array()) {
    const double x0 = left + q["col"].number() * cell, x1 = x0 + q["cols"].number() * cell;
    const double y0 = top + q["row"].number() * cell, y1 = y0 + q["rows"].number() * cell;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.5 * (x0 + x1), y0), Eigen::Vector2d(0.5 * (x0 + x1), y1),
                                     Eigen::Vector2d(x0, 0.5 * (y0 + y1)), Eigen::Vector2d(x1, 0.5 * (y0 + y1))})
      CHECK(nearest_colour_distance(r.image, canvas_pixel(r, p.x(), p.y()), outline, 1) < 30);
  }
}

TEST_CASE("fig8a: ellipsoids and frames at the model's means", "[figures][bimanual]") {
  const Rendered& r = rendered("fig8a");
  const json::Value& n = r.figure.numbers;
  const bimanual::PoseModelSummary s =
      bimanual::summarize_pose_model(bimanual::fit_pose_model(demonstrations()).gaussian);
  const double length = n["axis_length_m"].number();
  const render::Frame style;
  for (const auto& [key, hand] : {std::pair{"left", &s.left}, std::pair{"right", &s.right}}) {
    INFO(key);
    const json::Value& drawn = n[std::string(key) + "_drawn"];
    const Eigen::Vector3d mu = vec<3>(drawn["mean_position_m"]);
    CHECK((mu - hand->mean_position).norm() < 1e-9);
    CHECK(S3::distance(vec<4>(n["summary"][key]["mean_orientation_wxyz"]), hand->mean_orientation) < 1e-9);
    // The mean is marked (black), inside the ellipsoid (not background).
    CHECK(nearest_colour_distance(r.image, project(r, 0, mu), palette::black, 2) < 80);
    const Eigen::Matrix3d transform = mat<3>(drawn["ellipsoid_transform"]);
    CHECK((transform * transform.transpose() - hand->position_covariance).norm() < 1e-9);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d inside = mu + 0.6 * transform.col(k);
      const Eigen::Vector2d p = project(r, 0, inside);
      CHECK(!is_white(r.image, static_cast<int>(p.x()), static_cast<int>(p.y())));
      // Each axis ends at mu + length R e_k, in its colour (its tip ellipse is drawn there too).
      const Eigen::Vector3d tip = hand->mean_position + length * hand->axes.col(k);
      CHECK((vec<3>(drawn["axis_tips"].at(static_cast<std::size_t>(k))["tip_m"]) - tip).norm() < 1e-12);
      CHECK(nearest_colour_distance(r.image, project(r, 0, tip), style.colors[static_cast<std::size_t>(k)], 2) < 60);
    }
  }
  // Sec. IV: the left hand held horizontal, so its x1 axis (vertical) barely moves.
  const json::Value& left_tips = n["left_drawn"]["axis_tips"];
  CHECK(vec<3>(left_tips.at(0)["tip_standard_deviations_m"]).maxCoeff() <
        0.5 * vec<3>(left_tips.at(1)["tip_standard_deviations_m"]).maxCoeff());
}

TEST_CASE("fig6: the reproduced right orientation is the conditioned mean", "[figures][bimanual]") {
  const Rendered& r = rendered("fig6");
  const json::Value& n = r.figure.numbers;
  REQUIRE(r.figure.panels.size() == 1);
  const int id = n["demonstration_id"].integer();
  std::vector<const bimanual::Demonstration*> others;
  for (const auto& d : demonstrations())
    if (d.id != id) others.push_back(&d);
  REQUIRE(n["model_excludes_demonstration"].as_bool());
  const bimanual::RightOrientationModel model(
      bimanual::fit_pose_model(std::span<const bimanual::Demonstration* const>(others)).gaussian);
  const double length = n["axis_length_m"].number();
  const render::Frame style;
  REQUIRE(n["snapshots"].size() >= 3);
  for (const json::Value& s : n["snapshots"].as_array()) {
    INFO("t = " << s["t_s"].number());
    const bimanual::Pose pose = vec<14>(s["demonstrated_pose"]);
    const Eigen::Vector4d expected = model.condition(pose).gaussian.mean();
    const Eigen::Vector4d q_hat = vec<4>(s["reproduced_q_right"]);
    CHECK((q_hat - expected).norm() < 1e-9);
    CHECK(s["condition_report"]["converged"].as_bool());
    CHECK(s["rotation_error_rad"].number() ==
          Approx(S3::log(expected, bimanual::right_orientation(pose)).norm()).margin(1e-9));
    // Drawn: the reproduction's right frame (right column) with the conditioned axes, the
    // demonstration's (left column) with the demonstrated ones.
    const Eigen::Matrix3d r_hat = bimanual::rotation_matrix(q_hat);
    const Eigen::Matrix3d r_demo = bimanual::rotation_matrix(bimanual::right_orientation(pose));
    const Eigen::Vector3d o1 = vec<3>(s["drawn_right_origin_reproduction"]);
    const Eigen::Vector3d o0 = vec<3>(s["drawn_right_origin_demonstration"]);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector4f c = style.colors[static_cast<std::size_t>(k)];
      CHECK(nearest_colour_distance(r.image, project(r, 0, o1 + 0.8 * length * r_hat.col(k)), c, 2) < 60);
      CHECK(nearest_colour_distance(r.image, project(r, 0, o0 + 0.8 * length * r_demo.col(k)), c, 2) < 60);
    }
  }
}

TEST_CASE("fig6: moving the inputs moves the conditioned right orientation", "[figures][bimanual]") {
  const Figure moved = build_with("fig6", {{"left_offset_y", json::Value(0.05)},
                                           {"right_offset_x", json::Value(-0.04)},
                                           {"left_yaw_deg", json::Value(10.0)}});
  const Figure still = build("fig6");
  const int id = moved.numbers["demonstration_id"].integer();
  std::vector<const bimanual::Demonstration*> others;
  for (const auto& d : demonstrations())
    if (d.id != id) others.push_back(&d);
  const bimanual::RightOrientationModel model(
      bimanual::fit_pose_model(std::span<const bimanual::Demonstration* const>(others)).gaussian);
  const json::Value& a = moved.numbers["snapshots"];
  const json::Value& b = still.numbers["snapshots"];
  REQUIRE(a.size() == b.size());
  double largest_change = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const bimanual::Pose pose = vec<14>(a.at(k)["demonstrated_pose"]);
    const Eigen::Vector3d x_left = vec<3>(a.at(k)["query_x_left"]), x_right = vec<3>(a.at(k)["query_x_right"]);
    CHECK((x_left - bimanual::left_position(pose) - Eigen::Vector3d(0, 0.05, 0)).norm() < 1e-12);
    CHECK((x_right - bimanual::right_position(pose) - Eigen::Vector3d(-0.04, 0, 0)).norm() < 1e-12);
    const Eigen::Vector4d q_left = vec<4>(a.at(k)["query_q_left"]);
    // q_L turned by 10 degrees about the vertical: 5 degrees in S^3 tangent units.
    CHECK(S3::distance(q_left, bimanual::left_orientation(pose)) == Approx(5.0 * M_PI / 180.0).margin(1e-9));
    const Eigen::Vector4d expected = model.condition(x_left, q_left, x_right).gaussian.mean();
    CHECK((vec<4>(a.at(k)["reproduced_q_right"]) - expected).norm() < 1e-9);
    largest_change = std::max(largest_change, S3::distance(vec<4>(a.at(k)["reproduced_q_right"]),
                                                           vec<4>(b.at(k)["reproduced_q_right"])));
  }
  CHECK(largest_change > 0.01);
}

TEST_CASE("bimanual figures: bad parameters are named", "[figures][bimanual]") {
  const std::string missing = build_error("fig8b", {{"data", json::Value("assets/bimanual/missing.csv")}});
  CHECK_THAT(missing, Catch::Contains("parameters.data") && Catch::Contains("missing.csv"));
  CHECK_THAT(build_error("fig6", {{"demonstration", json::Value(999)}}),
             Catch::Contains("parameters.demonstration") && Catch::Contains("999"));
  CHECK_THAT(build_error("fig8a", {{"axis_length", json::Value(-1.0)}}), Catch::Contains("parameters.axis_length"));
  CHECK_THAT(build_error("fig7", {{"training_size", json::Value(20)}}), Catch::Contains("fig7"));
}

TEST_CASE("fig6: the hands are labelled, and a reproduction outside the demonstrated area has its error",
          "[figures][bimanual]") {
  const Rendered& r = rendered("fig6");
  const json::Value& n = r.figure.numbers;
  int l = 0, rr = 0;
  for (const render::Label& label : r.figure.panels[0].labels) {
    l += label.text == "L";
    rr += label.text == "R";
  }
  CHECK(l >= 3);  // once per column
  CHECK(rr >= 3);
  const json::Value& outside = n["new_location"];
  // Outside the grid of demonstrated locations, by more than the spacing of the hands' placements.
  CHECK(outside["distance_outside_demonstrated_area_m"].number() > 0.05);
  const double error = outside["mean_rotation_error_rad"].number();
  CHECK(std::isfinite(error));
  CHECK(error > 0.0);
  // Sec. IV: "This behavior generalizes outside the demonstration area": not far worse than inside.
  CHECK(error < 2.0 * outside["mean_rotation_error_inside_rad"].number());
  // Its reproduction is the conditioning of the Gaussian fitted to every demonstration.
  const bimanual::RightOrientationModel model(bimanual::fit_pose_model(demonstrations()).gaussian);
  const json::Value& reproduction = outside["reproduction"];
  const bimanual::Pose first = vec<14>(reproduction["demonstrated"].at(0));
  CHECK((model.condition(first).gaussian.mean() - vec<14>(reproduction["reproduced"].at(0)).tail<4>()).norm() < 1e-9);
  // And the heading says so, with the numbers.
  bool said = false;
  for (const render::Label& label : r.figure.panels[0].labels)
    said = said || label.text.find("outside the demonstrated area") != std::string::npos;
  CHECK(said);
}

TEST_CASE("fig6, fig8: the convergence table says what the pose Gaussian was fitted to", "[figures][bimanual]") {
  const auto what = [](const Figure& f) { return f.convergence.front().what; };
  CHECK(what(build_with("fig6", {})) == "the Gaussian on ℬ of the other 17 demonstrations");
  CHECK(what(build_with("fig6", {{"leave_out", json::Value(false)}})) == "the Gaussian on ℬ of all 18 demonstrations");
  CHECK(what(rendered("fig8a").figure) == "the Gaussian on ℬ of all 1,800 poses");
}
