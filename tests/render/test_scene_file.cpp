// Scene files: the examples in assets/scenes build; malformed files give errors naming the file
// and the problem; the camera survives a JSON round trip.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "scenes/camera_json.hpp"
#include "scenes/scene_file.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using Catch::Matchers::Contains;

namespace {

// The error message of parsing `text` as "bad.json" (fails the test if it parses).
std::string error_of(const std::string& text) {
  try {
    scenes::parse_scene(text, "bad.json");
  } catch (const scenes::SceneFileError& e) {
    return e.what();
  }
  FAIL("the scene parsed: " << text);
  return "";
}

const std::string kGaussian =
    R"({"name": "g", "mean": [0, 0, 1], "covariance": [[0.1, 0], [0, 0.1]]})";

}  // namespace

TEST_CASE("every example scene in assets/scenes builds") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("assets/scenes"))) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path());
    const scenes::SceneFile file = scenes::load_scene_file(entry.path().string());
    CHECK(file.size.width > 0);
    ++count;
  }
  CHECK(count >= 1);
}

TEST_CASE("the example product scene carries the engine's product and heatmap") {
  const auto file = scenes::load_scene_file(test::source_path("assets/scenes/product_of_three.json"));
  REQUIRE(file.field);
  CHECK(file.field->gaussians.size() == 3);
  REQUIRE(file.scene.sphere.heatmap);
  CHECK(file.scene.sphere.heatmap->field.terms.size() == 3);
  CHECK(file.scene.sphere.heatmap->low < file.scene.sphere.heatmap->high);
  CHECK(file.gaussians.contains("product"));
  CHECK_FALSE(file.scene.tangent_planes.empty());
  CHECK_FALSE(file.scene.polylines.empty());
}

TEST_CASE("malformed scene files give errors naming the file and the problem") {
  SECTION("bad JSON: file, line and column") {
    CHECK_THAT(error_of("{\n  \"camera\": {,}\n}"), Contains("bad.json:2:"));
  }
  SECTION("unknown field") {
    const std::string e = error_of(R"({"camra": {}})");
    CHECK_THAT(e, Contains("bad.json"));
    CHECK_THAT(e, Contains("unknown field 'camra'"));
  }
  SECTION("unknown field deeper down") {
    CHECK_THAT(error_of(R"({"camera": {"azimuth": 3}})"), Contains("unknown field 'azimuth'"));
  }
  SECTION("wrong type") {
    const std::string e = error_of(R"({"camera": {"distance": "far"}})");
    CHECK_THAT(e, Contains("bad.json"));
    CHECK_THAT(e, Contains("camera.distance"));
  }
  SECTION("non-unit mean") {
    const std::string e = error_of(
        R"({"gaussians": [{"name": "g", "mean": [0, 0, 2], "covariance": [[0.1, 0], [0, 0.1]]}]})");
    CHECK_THAT(e, Contains("gaussians[0].mean"));
    CHECK_THAT(e, Contains("norm"));
  }
  SECTION("covariance that is not positive definite") {
    const std::string e = error_of(
        R"({"gaussians": [{"name": "g", "mean": [0, 0, 1], "covariance": [[0.1, 0.2], [0.2, 0.1]]}]})");
    CHECK_THAT(e, Contains("gaussians[0].covariance"));
    CHECK_THAT(e, Contains("positive definite"));
  }
  SECTION("a heatmap naming a Gaussian that does not exist") {
    const std::string e = error_of(R"({"gaussians": [)" + kGaussian +
                                   R"(], "sphere": {"heatmap": {"field": "product", "gaussians": ["h"]}}})");
    CHECK_THAT(e, Contains("no Gaussian named 'h'"));
  }
  SECTION("an unknown colour map") {
    const std::string e = error_of(R"({"gaussians": [)" + kGaussian +
                                   R"(], "sphere": {"heatmap": {"field": "product", "gaussians": ["g"], "colormap": "rainbow"}}})");
    CHECK_THAT(e, Contains("sphere.heatmap.colormap"));
    CHECK_THAT(e, Contains("rainbow"));
  }
  SECTION("an ellipsoid whose covariance is not symmetric") {
    const std::string e = error_of(
        R"({"ellipsoids": [{"center": [0, 0, 0], "covariance": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}]})");
    CHECK_THAT(e, Contains("ellipsoids[0].covariance"));
  }
  SECTION("a missing file") {
    try {
      scenes::load_scene_file("/no/such/dir/scene.json");
      FAIL("a missing file loaded");
    } catch (const scenes::SceneFileError& e) {
      CHECK_THAT(std::string(e.what()), Contains("/no/such/dir/scene.json"));
    }
  }
}

TEST_CASE("the camera is written to and read from JSON text") {
  render::Camera camera;
  camera.azimuth_deg = 123.5;
  camera.elevation_deg = -12.25;
  camera.distance = 5.5;
  camera.target = Eigen::Vector3d(0.1, -0.2, 0.3);
  camera.fov_deg = 42.0;
  camera.orthographic = true;
  camera.ortho_height = 3.25;
  const std::string text = json::dump(scenes::camera_to_json(camera));
  const render::Camera back = scenes::camera_from_json(json::parse(text));
  CHECK(back.azimuth_deg == camera.azimuth_deg);
  CHECK(back.elevation_deg == camera.elevation_deg);
  CHECK(back.distance == camera.distance);
  CHECK(back.target == camera.target);
  CHECK(back.fov_deg == camera.fov_deg);
  CHECK(back.orthographic == camera.orthographic);
  CHECK(back.ortho_height == camera.ortho_height);
  CHECK_THROWS_AS(scenes::camera_from_json(json::parse(R"({"elevation_deg": 91})")),
                  scenes::SceneFileError);
}

TEST_CASE("a chart's grid and tick switches are read, a wrong type named by its path") {
  const scenes::SceneFile file = scenes::parse_scene(
      R"({"charts": [{"x_grid": true, "x_axis_ticks": false}, {}]})", "chart.json");
  REQUIRE(file.scene.charts.size() == 2);
  CHECK(file.scene.charts[0].x_grid);
  CHECK_FALSE(file.scene.charts[0].x_axis_ticks);
  CHECK_FALSE(file.scene.charts[1].x_grid);  // the defaults: no vertical grid, ticks written
  CHECK(file.scene.charts[1].x_axis_ticks);
  CHECK_THAT(error_of(R"({"charts": [{"x_grid": 3}]})"), Contains("charts[0].x_grid"));
}

TEST_CASE("a chart's matrix takes the diverging map and fixed decimals, a heatmap does not") {
  const scenes::SceneFile file = scenes::parse_scene(
      R"({"charts": [{"matrix": {"values": [[1, -0.5]], "colormap": "diverging", "value_decimals": 2}}]})",
      "matrix.json");
  REQUIRE(file.scene.charts.at(0).matrix);
  CHECK(file.scene.charts[0].matrix->colormap == render::Colormap::diverging);
  CHECK(file.scene.charts[0].matrix->value_decimals == 2);
  CHECK_THAT(error_of(R"({"charts": [{"matrix": {"values": [[1]], "value_decimals": 9}}]})"),
             Contains("charts[0].matrix.value_decimals"));
  CHECK_THAT(error_of(R"({"gaussians": [)" + kGaussian +
                      R"(], "sphere": {"heatmap": {"field": "product", "gaussians": ["g"], "colormap": "diverging"}}})"),
             Contains("sphere.heatmap.colormap"));
}

TEST_CASE("a chart is read by walking its field list: every listed field, nothing else") {
  // axis_color and a box's stroke are listed in render/scene_fields.hpp and so read, with no
  // reading code of their own.
  const scenes::SceneFile file = scenes::parse_scene(R"({"charts": [{
      "axis_color": [0.5, 0, 0], "font_size": 20, "title": "e_{rot}",
      "boxes": [{"x": 1, "whisker_low": 0, "q1": 1, "median": 2, "q3": 3, "whisker_high": 4,
                 "stroke": [0, 0, 1], "outliers": [5, 6]}],
      "lines": [{"points": [[0, 1], [2, 3]], "width": 4}]}]})", "walk.json");
  const render::Chart& c = file.scene.charts.at(0);
  CHECK(c.axis_color.isApprox(render::rgba(0.5f, 0.0f, 0.0f)));
  CHECK(c.font_size == 20.0f);
  CHECK(c.title == "e_{rot}");
  REQUIRE(c.boxes.size() == 1);
  CHECK(c.boxes[0].stroke.isApprox(render::rgba(0.0f, 0.0f, 1.0f)));
  CHECK(c.boxes[0].outliers == std::vector<float>{5.0f, 6.0f});
  REQUIRE(c.lines.size() == 1);
  CHECK(c.lines[0].points.at(1).isApprox(Eigen::Vector2f(2.0f, 3.0f)));
  CHECK(c.lines[0].width == 4.0f);
  // A member the list does not name, a field a file does not write, a required one missing, a
  // value beyond its listed bound: each named by its path.
  CHECK_THAT(error_of(R"({"charts": [{"colour": [0, 0, 0]}]})"), Contains("unknown field 'colour'"));
  CHECK_THAT(error_of(R"({"charts": [{"matrix": {"values": [[1]], "rows": 1}}]})"),
             Contains("unknown field 'rows'"));
  CHECK_THAT(error_of(R"({"charts": [{"boxes": [{"x": 1, "q1": 0, "median": 0, "q3": 0, "whisker_high": 0}]}]})"),
             Contains("whisker_low"));
  CHECK_THAT(error_of(R"({"charts": [{"font_size": 1000}]})"), Contains("charts[0].font_size"));
  CHECK_THAT(error_of(R"({"charts": [{"lines": [{"width": -1}]}]})"), Contains("charts[0].lines[0].width"));
  CHECK_THAT(error_of(R"({"charts": [{"x_tick_labels": [3]}]})"), Contains("charts[0].x_tick_labels[0]"));
}
