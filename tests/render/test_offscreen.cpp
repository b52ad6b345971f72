// The offscreen path end to end: context, multisampled target, renderer, read-back.
#include <catch2/catch.hpp>

#include <cmath>

#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "tests/render/gl_fixture.hpp"

using namespace riemlab;
using render::rgba;

TEST_CASE("the headless context is a llvmpipe 3.3+ core context") {
  auto& context = test::gl_context();
  const std::string description = context.description();
  INFO(context.provider() << ": " << description);
  CHECK(description.find("llvmpipe") != std::string::npos);
  GLint major = 0;
  context.gl().GetIntegerv(GL_MAJOR_VERSION, &major);
  CHECK(major >= 4);
}

TEST_CASE("an empty scene gives the background only") {
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  render::OffscreenTarget target(context.gl(), {96, 64, 4, render::TargetFormat::rgba8});
  render::Scene scene;
  scene.sphere.visible = false;
  scene.background = rgba(0.2f, 0.4f, 0.6f);
  renderer.draw(scene, scene.camera, {96, 64});
  const render::Image image = target.read_rgba();
  REQUIRE(image.width == 96);
  REQUIRE(image.height == 64);
  int worst = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      worst = std::max(worst, test::colour_distance(image, x, y, {0.2f, 0.4f, 0.6f}));
  CHECK(worst <= 1);
  CHECK(image.pixel(5, 5)[3] == 255);
}

TEST_CASE("a marker at a sphere point lands on the pixel the camera projects it to") {
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  const render::Viewport viewport{320, 240};
  render::OffscreenTarget target(context.gl(), {viewport.width, viewport.height, 4});
  render::Scene scene;
  scene.background = rgba(1, 1, 1);
  scene.sphere.color = rgba(0.5f, 0.5f, 0.5f);
  scene.camera.azimuth_deg = 40.0;
  scene.camera.elevation_deg = 20.0;
  const Eigen::Vector3f point = Eigen::Vector3f(0.6f, 0.5f, 0.4f).normalized();
  render::Marker marker;
  marker.position = point;
  marker.color = rgba(1.0f, 0.0f, 0.0f);
  marker.size = 9.0f;
  scene.markers.push_back(marker);
  renderer.draw(scene, scene.camera, viewport);
  const render::Image image = target.read_rgba();

  const auto expected = scene.camera.project(point.cast<double>(), viewport);
  REQUIRE(expected);
  // Centroid of the red pixels.
  double sx = 0.0, sy = 0.0;
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto c = test::rgb_at(image, x, y);
      if (c[0] > 200 && c[1] < 60 && c[2] < 60) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++count;
      }
    }
  }
  REQUIRE(count > 20);
  CHECK(std::abs(sx / count - expected->x()) < 0.5);
  CHECK(std::abs(sy / count - expected->y()) < 0.5);
  // And the pixel under the projection is the marker's colour.
  CHECK(test::colour_distance(image, static_cast<int>(expected->x()), static_cast<int>(expected->y()),
                              {1.0f, 0.0f, 0.0f}) <= 2);
}
