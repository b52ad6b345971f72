// The heatmap shows the engine's own numbers: the field as drawn (baked into a texture, looked up
// per fragment by shaders/sphere.frag), read back raw from a float target at chosen pixels,
// equals the engine's value (Gaussian::log_density, eq. 6 / 12) at the sphere point under each
// pixel centre, away from the antipodes of the means.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scenes/scene_file.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "tests/render/gl_fixture.hpp"

using namespace riemlab;

namespace {

const char* kScene = R"({
  "camera": {"azimuth_deg": 50, "elevation_deg": 35, "distance": 3.5},
  "gaussians": [
    {"name": "a", "mean": [0.6, 0.0, 0.8], "covariance": [[0.06, 0.02], [0.02, 0.03]]},
    {"name": "b", "mean": [0.0, 0.6, 0.8], "covariance": [[0.04, -0.01], [-0.01, 0.08]]},
    {"name": "c", "mean": [0.48, 0.6, 0.64], "covariance": [[0.05, 0.0], [0.0, 0.05]]},
    {"name": "south", "mean": [0.0, 0.0, -1.0], "covariance": [[0.3, 0.0], [0.0, 0.2]]}
  ],
  "sphere": {"heatmap": FIELD}
})";

std::string scene_text(const std::string& field) {
  std::string s = kScene;
  s.replace(s.find("FIELD"), 5, field);
  return s;
}

// Compares the float target with the engine at pixels spread over the whole image.
void check_field(const std::string& field, bool orthographic) {
  scenes::SceneFile file = scenes::parse_scene(scene_text(field), "heatmap-test.json");
  REQUIRE(file.field);
  if (orthographic) {
    file.scene.camera.orthographic = true;
    file.scene.camera.ortho_height = 2.4;
  }
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  const render::Viewport viewport{256, 192};
  render::OffscreenTarget target(context.gl(),
                                 {viewport.width, viewport.height, 1, render::TargetFormat::r32f});
  renderer.draw_field_values(file.scene, file.scene.camera, viewport);
  const render::FloatImage values = target.read_float();

  const double range = file.scene.sphere.heatmap->high - file.scene.sphere.heatmap->low;
  REQUIRE(range > 0.0);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> px(0, viewport.width - 1), py(0, viewport.height - 1);
  int on_sphere = 0, off_sphere = 0;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const int x = px(rng), y = py(rng);
    const render::Ray ray = file.scene.camera.unproject({x + 0.5, y + 0.5}, viewport);
    const auto hit = render::intersect_sphere(ray);
    const float got = values.at(x, y);
    if (!hit) {
      // Rays that miss (with a margin for float rounding at the rim) give NaN.
      const double b = ray.origin.dot(ray.direction);
      const double miss = (ray.origin - b * ray.direction).norm() - 1.0;
      if (miss > 1e-4) {
        CHECK(std::isnan(got));
        ++off_sphere;
      }
      continue;
    }
    // Skip the rim, where a ray grazes the sphere and the hit point is ill-conditioned.
    if (std::abs(hit->normalized().dot(ray.direction)) < 0.05) continue;
    // And the antipodes of the means (the cut locus), where the field is not smooth (a cone, and a
    // jump of pi^2 (lambda_max - lambda_min) / 2 across it): the baked field (render/field_grid.hpp)
    // smooths it over a texel, an error ~ h^2 pi^2 (lambda_max - lambda_min) / (8 rho^2) at angle
    // rho from the antipode (h = 2/256 rad), under 1e-3 of the range beyond ~0.1 rad here.
    // tests/render/test_field_grid.cpp holds it to its pointwise bound everywhere else.
    bool at_antipode = false;
    for (const auto& g : file.field->gaussians) at_antipode |= hit->normalized().dot(-g.mean()) > std::cos(0.15);
    if (at_antipode) continue;
    REQUIRE_FALSE(std::isnan(got));
    const double expected = file.field->value(hit->normalized());
    worst = std::max(worst, std::abs(got - expected) / range);
    ++on_sphere;
  }
  INFO(field << (orthographic ? " (orthographic)" : " (perspective)"));
  CHECK(on_sphere > 500);
  CHECK(off_sphere > 100);
  CHECK(worst < 1e-3);
}

}  // namespace

TEST_CASE("the product heatmap (eq. 12) matches the engine pixel by pixel") {
  check_field(R"({"field": "product", "gaussians": ["a", "b", "c"]})", false);
  check_field(R"({"field": "product", "gaussians": ["a", "b", "c"]})", true);
}

TEST_CASE("a single Gaussian's and a mixture's heatmaps match the engine") {
  check_field(R"({"field": "gaussian", "gaussians": ["south"]})", false);
  check_field(R"({"field": "mixture", "gaussians": ["a", "b", "south"], "weights": [1, 2, 3]})",
              false);
}

TEST_CASE("a heatmap whose constant is off by a little is caught") {
  // The comparison is sharp: perturbing one term's constant by 1% of the range must fail it.
  scenes::SceneFile file = scenes::parse_scene(
      scene_text(R"({"field": "product", "gaussians": ["a", "b", "c"]})"), "heatmap-test.json");
  auto& heatmap = *file.scene.sphere.heatmap;
  heatmap.field.terms[0].constant += 0.01f * (heatmap.high - heatmap.low);
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  const render::Viewport viewport{64, 64};
  render::OffscreenTarget target(context.gl(), {64, 64, 1, render::TargetFormat::r32f});
  renderer.draw_field_values(file.scene, file.scene.camera, viewport);
  const render::FloatImage values = target.read_float();
  const auto hit = render::intersect_sphere(file.scene.camera.unproject({32.5, 32.5}, viewport));
  REQUIRE(hit);
  const double expected = file.field->value(hit->normalized());
  CHECK(std::abs(values.at(32, 32) - expected) / (heatmap.high - heatmap.low) > 5e-3);
}

TEST_CASE("the heatmap's colours run from blue (low) to red (high)") {
  scenes::SceneFile file = scenes::parse_scene(
      scene_text(R"({"field": "gaussian", "gaussians": ["a"], "colorbar": false, "range": [-10, 1.5]})"), "heatmap-test.json");
  file.scene.camera.azimuth_deg = 0.0;
  file.scene.camera.elevation_deg = 53.13;  // looking at the mean (0.6, 0, 0.8)
  file.scene.markers.clear();  // only the heatmap
  file.scene.polylines.clear();
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  const render::Viewport viewport{200, 200};
  render::OffscreenTarget target(context.gl(), {200, 200, 4});
  renderer.draw(file.scene, file.scene.camera, viewport);
  const render::Image image = target.read_rgba();
  const auto centre = test::rgb_at(image, 100, 100);  // the mean: the highest value
  const auto rim = test::rgb_at(image, 100, 100 + 85);  // far from the mean: low
  INFO("centre " << centre.transpose() << ", rim " << rim.transpose());
  CHECK(centre[0] > 2 * centre[2]);  // red
  CHECK(rim[2] > 2 * rim[0]);        // blue
}
