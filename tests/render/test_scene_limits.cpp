// The limits of scenes (render/scene.hpp, scenes/scene_limits.hpp, docs/scene-format.md
// "Limits") and the drawing of what lies at their edges: the documented table matches the code,
// inputs of issue 11 that are drawn are drawn correctly (a flat field, an azimuth of 1e308, a
// chart line of 500,000 points, labels at the image's edge), and the drawing code stays bounded
// and finite for scenes no reader checked (tiny dashes, points at infinity, data far off a chart).
#include <catch2/catch.hpp>

#include "engine/learn/demonstrations.hpp"
#include "engine/learn/model_file.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "app/gui/input_event.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/scene_limits.hpp"
#include "render/flat_batch.hpp"
#include "render/offscreen_target.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"
#include "tests/render/gl_fixture.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using Catch::Matchers::Contains;

namespace {

std::string read_text(const std::string& relative) {
  std::ifstream in(test::source_path(relative));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A limit's value as docs/scene-format.md writes it: integers in full, others as %g.
std::string doc_value(double v) {
  char buffer[32];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(v));
  } else {
    std::snprintf(buffer, sizeof buffer, "%g", v);
  }
  return buffer;
}

scenes::SceneFile regression(const std::string& name) {
  return scenes::load_scene_file(test::source_path("tests/fuzz/regressions/scene_file/" + name));
}

render::Image draw(const render::Scene& scene, render::Viewport viewport) {
  auto& context = test::gl_context();
  static render::Renderer renderer(context.gl());
  render::OffscreenTarget target(context.gl(), {viewport.width, viewport.height, 4});
  renderer.draw(scene, scene.camera, viewport);
  return target.read_rgba();
}

// The smallest and largest x and y of the overlay's vertices.
struct Bounds {
  float x0 = std::numeric_limits<float>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  std::size_t vertices = 0;
};

Bounds overlay_bounds(const render::Scene& scene, const render::Viewport& viewport) {
  static render::Overlay overlay = render::Overlay::headless();
  const ImDrawData& data = overlay.draw_lists(scene, scene.camera, viewport);
  Bounds b;
  for (int l = 0; l < data.CmdListsCount; ++l) {
    for (const ImDrawVert& v : data.CmdLists[l]->VtxBuffer) {
      REQUIRE(std::isfinite(v.pos.x));
      REQUIRE(std::isfinite(v.pos.y));
      b.x0 = std::min(b.x0, v.pos.x);
      b.x1 = std::max(b.x1, v.pos.x);
      b.y0 = std::min(b.y0, v.pos.y);
      b.y1 = std::max(b.y1, v.pos.y);
      ++b.vertices;
    }
  }
  return b;
}

render::Polyline line_through(std::vector<Eigen::Vector3f> points) {
  render::Polyline line;
  line.points = std::move(points);
  return line;
}

}  // namespace

TEST_CASE("docs/scene-format.md lists every limit with the value the code uses", "[limits]") {
  const std::string doc = read_text("docs/scene-format.md");
  const auto listed = [&](std::string_view name, double value) {
    INFO(name << " = " << doc_value(value));
    std::string row = "`";  // (in steps: GCC 12 warns -Wrestrict on "`" + std::string)
    row += std::string(name) + "` = " + doc_value(value);
    CHECK_THAT(doc, Contains(row));
  };
  for (const scenes::NamedLimit& limit : scenes::all_limits()) listed(limit.name, limit.value);
  listed("kMaxReplayEvents", gui::kMaxReplayEvents);
  listed("kMaxReplayFrame", gui::kMaxReplayFrame);
  listed("kMaxEventCoordinate", gui::kMaxEventCoordinate);
  listed("kMaxScrollNotches", gui::kMaxScrollNotches);
  listed("kMaxEventText", static_cast<double>(gui::kMaxEventText));
  listed("kMaxFactors", kMaxFactors);
  listed("kMaxDim", kMaxDim);
  listed("kMaxFactorDim", kMaxFactorDim);
  listed("kMaxNameLength", static_cast<double>(kMaxNameLength));
  listed("kMaxSamples", static_cast<double>(learn::kMaxSamples));
  listed("kMaxDemonstrations", static_cast<double>(learn::kMaxDemonstrations));
  listed("kMaxMagnitude", learn::kMaxMagnitude);
  listed("kSphereNormTolerance", learn::kSphereNormTolerance);
  listed("kMaxComponents", learn::kMaxComponents);
  listed("kMaxFrames", learn::kMaxFrames);
  CHECK(scenes::all_limits().size() >= 40);
}

TEST_CASE("a range is drawable when it is one in float precision", "[limits]") {
  CHECK(render::drawable_range(0.0, 1.0));
  CHECK(render::drawable_range(-1e30, 1e30));
  CHECK(render::drawable_range(1e-20, 2e-20));
  CHECK_FALSE(render::drawable_range(0.0, 1e-46));  // [0, 0] in float: issue 11, crash 2
  CHECK_FALSE(render::drawable_range(1.0, 1.0 + 1e-9));  // the same float twice
  CHECK_FALSE(render::drawable_range(-1e308, 1e308));
  CHECK_FALSE(render::drawable_range(1.0, 0.0));
  CHECK_FALSE(render::drawable_range(std::nan(""), 1.0));
}

TEST_CASE("a flat heatmap field is drawn in one colour, its colour bar centred on its value",
          "[limits][heatmap]") {
  // A covariance of 1e20: log N(x) = -log(2 pi 1e20) everywhere (issue 11, crash 5).
  const scenes::SceneFile file = regression("heatmap_flat_covariance_1e20.json");
  REQUIRE(file.scene.sphere.heatmap);
  const double value = -std::log(2.0 * std::numbers::pi * 1e20);
  const render::Heatmap& h = *file.scene.sphere.heatmap;
  CHECK(h.low == Approx(value - 0.5).epsilon(1e-6));
  CHECK(h.high == Approx(value + 0.5).epsilon(1e-6));
  CHECK(render::drawable_range(h.low, h.high));
  // The field evaluates to the middle of that range at every pixel of the sphere.
  render::Scene scene = file.scene;
  const render::Image image = draw(scene, {64, 64});
  const Eigen::Vector3f middle = render::colormap(render::Colormap::paper, 0.5f);
  // Lambert shading scales the colour: compare its direction, not its brightness.
  const Eigen::Vector3f centre = test::rgb_at(image, 32, 32).cast<float>();
  const Eigen::Vector3f side = test::rgb_at(image, 26, 36).cast<float>();
  CHECK(centre.normalized().dot(middle.normalized()) > 0.99f);
  CHECK(side.normalized().dot(middle.normalized()) > 0.99f);
}

TEST_CASE("SphereFieldModel::range never recurses and refuses a field float cannot hold",
          "[limits][heatmap]") {
  scenes::SphereFieldModel model;
  model.kind = scenes::FieldKind::gaussian;
  model.gaussians.emplace_back(Eigen::Vector3d(0, 0, 1), Eigen::Matrix2d::Identity() * 1e20);
  render::Camera inside;  // the eye inside the sphere sees no vertex from outside
  inside.distance = 0.5;
  const auto [lo, hi] = model.range(&inside);
  CHECK(lo < hi);
  CHECK(render::drawable_range(lo, hi));
  model.gaussians = {Gaussian<Sphere2>(Eigen::Vector3d(0, 0, 1), Eigen::Matrix2d::Identity() * 1e-31)};
  CHECK_THROWS_WITH(model.range(), Contains("beyond the +-1e+30 a heatmap can draw"));
}

TEST_CASE("mixture weights of any scale are normalised without overflow", "[limits][heatmap]") {
  const scenes::SceneFile huge = regression("heatmap_mixture_weights_1e308.json");
  std::string text = read_text("tests/fuzz/regressions/scene_file/heatmap_mixture_weights_1e308.json");
  text.replace(text.find("[1e308, 1e308]"), 14, "[1, 1]");
  const scenes::SceneFile ones = scenes::parse_scene(text, "ones.json");
  REQUIRE(huge.field);
  CHECK(huge.field->weights == std::vector<double>{0.5, 0.5});
  CHECK(huge.scene.sphere.heatmap->low == ones.scene.sphere.heatmap->low);
  CHECK(huge.scene.sphere.heatmap->high == ones.scene.sphere.heatmap->high);
}

TEST_CASE("an azimuth of 1e308 is drawn as that angle reduced modulo 360", "[limits][camera]") {
  const scenes::SceneFile file = regression("camera_azimuth_1e308.json");
  CHECK(std::abs(file.scene.camera.azimuth_deg) < 360.0);
  CHECK(file.scene.camera.azimuth_deg == std::fmod(1e308, 360.0));
  const render::Image image = draw(file.scene, {64, 64});
  // The red sphere fills the middle of the picture (it was blank).
  const Eigen::Vector3i centre = test::rgb_at(image, 32, 32);
  CHECK(centre.x() > 100);
  CHECK(centre.y() < 60);
}

TEST_CASE("chart tick labels and colour-bar labels stay inside the image", "[limits][overlay]") {
  SECTION("a chart filling the image, with the widest labels at both axes") {
    const scenes::SceneFile file = regression("chart_at_image_edge.json");
    const Bounds b = overlay_bounds(file.scene, file.size);
    CHECK(b.vertices > 0);
    CHECK(b.x0 >= 0.0f);
    CHECK(b.x1 <= static_cast<float>(file.size.width));
    CHECK(b.y1 <= static_cast<float>(file.size.height));
  }
  SECTION("a colour bar whose ticks read -123457 to 0.000123") {
    render::Scene scene;
    scene.sphere.heatmap = render::Heatmap{};
    scene.sphere.heatmap->low = -123456.7f;
    scene.sphere.heatmap->high = 0.000123f;
    scene.sphere.heatmap->colorbar_label = "a long caption of the colour bar";
    for (const int width : {300, 1024}) {
      const Bounds b = overlay_bounds(scene, {width, 600});
      CHECK(b.x1 <= static_cast<float>(width));
      CHECK(b.x0 >= 0.0f);
    }
  }
}

TEST_CASE("a chart line of 500,000 points is drawn", "[limits][overlay]") {
  // Issue 11, crash 3: ImDrawList::AddPolyline put 500,000 x 5 normals on the stack.
  render::Scene scene;
  scene.sphere.visible = false;
  render::Chart chart;
  chart.origin = {0.0f, 0.0f};
  chart.size = {256.0f, 256.0f};
  chart.x_range = {0.0f, 1.0f};
  chart.y_range = {-1.0f, 1.0f};
  render::ChartLine line;
  line.color = render::rgba(1.0f, 0.0f, 0.0f);
  for (int i = 0; i < 500'000; ++i) {
    const float t = static_cast<float>(i) / 500'000.0f;
    line.points.emplace_back(t, std::sin(40.0f * t));
  }
  chart.lines.push_back(line);
  scene.charts.push_back(chart);
  const Bounds b = overlay_bounds(scene, {256, 256});
  CHECK(b.vertices > 1000);
  CHECK(b.vertices < 4 * 500'000);  // consecutive points in one 0.02-pixel square are dropped
  const render::Image image = draw(scene, {256, 256});
  int red = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) red += test::colour_distance(image, x, y, {1.0f, 0.0f, 0.0f}) < 60;
  CHECK(red > 2000);
}

TEST_CASE("chart data far outside the axes are clipped in double precision", "[limits][overlay]") {
  render::Scene scene;
  scene.sphere.visible = false;
  render::Chart chart;
  chart.origin = {0.0f, 0.0f};
  chart.size = {200.0f, 200.0f};
  render::ChartLine line;
  line.color = render::rgba(0.0f, 0.0f, 1.0f);
  line.width = 3.0f;
  // From the middle of the left edge to x = 1e30 at the same height: a horizontal line.
  line.points = {{0.0f, 0.5f}, {1e30f, 0.5f}};
  chart.lines.push_back(line);
  scene.charts.push_back(chart);
  const Bounds b = overlay_bounds(scene, {200, 200});
  CHECK(b.x1 <= 200.0f);
  const render::Image image = draw(scene, {200, 200});
  // Half way across the plot area, at the line's height (the plot spans y = 16 .. 148.8).
  const int y = static_cast<int>(std::round(148.8 - 0.5 * (148.8 - 16.0)));
  CHECK(test::colour_distance(image, 120, y, {0.0f, 0.0f, 1.0f}) < 80);
}

TEST_CASE("a dashed polyline draws at most kMaxDashesPerLine dashes, whatever its dash",
          "[limits][flat_batch]") {
  render::Camera camera;
  render::FlatBatch batch(camera, {256, 256});
  render::Polyline line = line_through({{-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}});
  line.dashed = true;
  line.dash_length = 1e-30f;  // issue 11, crash 6: the dash loop never advanced
  line.gap_length = 1e-30f;
  batch.add_polyline(line, 0.0f);
  // A dash is one segment of two triangles.
  CHECK(batch.vertices().size() <= 6u * static_cast<std::size_t>(render::kMaxDashesPerLine) + 6u);
  CHECK(batch.vertices().size() > 0u);
  SECTION("a dash stretched to fit draws as many dashes as the limit allows") {
    render::FlatBatch long_line(camera, {256, 256});
    line.dash_length = 1e-5f;
    line.gap_length = 1e-5f;
    long_line.add_polyline(line, 0.0f);
    CHECK(long_line.vertices().size() / 6 == Approx(render::kMaxDashesPerLine).epsilon(0.01));
  }
}

TEST_CASE("a point at infinity breaks a line instead of poisoning it", "[limits][flat_batch]") {
  render::Camera camera;
  const float inf = std::numeric_limits<float>::infinity();
  for (const bool dashed : {false, true}) {
    render::FlatBatch batch(camera, {256, 256});
    render::Polyline line = line_through({{-1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {inf, 0.0f, 0.0f},
                                          {0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 1.0f}});
    line.dashed = dashed;
    batch.add_polyline(line, 0.0f);
    CHECK_FALSE(batch.empty());
    for (const render::FlatVertex& v : batch.vertices()) CHECK(v.clip.allFinite());
  }
}

TEST_CASE("check_drawable names what a builder made beyond the limits", "[limits]") {
  render::Scene scene;
  scene.polylines.push_back(line_through({{0.0f, 0.0f, 1.0f}, {std::nanf(""), 0.0f, 0.0f}}));
  CHECK_THROWS_WITH(scenes::check_drawable(scene, "panel 0: "),
                    Contains("panel 0: polylines[0].points[1]") && Contains("beyond +-1000"));
  scene.polylines.clear();
  scene.charts.emplace_back();
  scene.charts[0].y_ticks = 1000;
  CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("charts[0].y_ticks"));
  scene.charts[0].y_ticks = 5;
  scene.charts[0].y_range = {0.0f, 0.0f};
  CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("charts[0].y_range"));
  scene.charts.clear();
  scene.camera.fov_deg = 1e-300;
  CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("camera.fov_deg"));
}
