// The pixels of a drawn geodesic arc lie on the projection of the geodesic, and the projection is
// covered by the arc's pixels.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "scenes/sphere_curves.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "tests/render/gl_fixture.hpp"

using namespace riemlab;
using render::rgba;

namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

struct ArcCase {
  Eigen::Vector3d from, to;
  bool dashed;
};

}  // namespace

TEST_CASE("a geodesic arc is drawn on the projection of the geodesic") {
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  const render::Viewport viewport{400, 300};
  render::OffscreenTarget target(context.gl(), {viewport.width, viewport.height, 4});

  const ArcCase cases[] = {
      {Eigen::Vector3d(1, 0.2, 0.3).normalized(), Eigen::Vector3d(0.1, 1, 0.5).normalized(), false},
      {Eigen::Vector3d(0.9, -0.4, 0.1).normalized(), Eigen::Vector3d(0.3, 0.2, 0.95).normalized(), true},
  };
  for (const ArcCase& c : cases) {
    render::Scene scene;
    scene.background = rgba(1, 1, 1);
    scene.sphere.color = rgba(0.6f, 0.6f, 0.6f);
    scene.camera.azimuth_deg = 30.0;
    scene.camera.elevation_deg = 25.0;
    render::Polyline arc;
    arc.points = scenes::geodesic(c.from, c.to, 128);
    arc.color = rgba(0.0f, 0.0f, 1.0f);
    arc.width = 3.0f;
    arc.dashed = c.dashed;
    scene.polylines.push_back(arc);
    renderer.draw(scene, scene.camera, viewport);
    const render::Image image = target.read_rgba();

    // The geodesic sampled much more finely than it was drawn, projected.
    const auto fine = scenes::geodesic(c.from, c.to, 2048);
    std::vector<Eigen::Vector2d> projected;
    for (const auto& p : fine) projected.push_back(*scene.camera.project(p.cast<double>(), viewport));
    const auto distance_to_curve = [&](const Eigen::Vector2d& p) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < projected.size(); ++i) {
        best = std::min(best, distance_to_segment(p, projected[i], projected[i + 1]));
      }
      return best;
    };
    int blue = 0;
    double worst = 0.0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const auto rgb = test::rgb_at(image, x, y);
        if (rgb[2] > 150 && rgb[0] < 60 && rgb[1] < 60) {  // clearly the arc's colour
          ++blue;
          worst = std::max(worst, distance_to_curve({x + 0.5, y + 0.5}));
        }
      }
    }
    INFO("dashed " << c.dashed << ", blue pixels " << blue);
    REQUIRE(blue > 100);
    // Half the width, plus the anti-aliasing of a pixel.
    CHECK(worst <= 1.5 + 1.0);
    // The solid arc covers its projection: the pixel under every sample point is the arc's.
    if (!c.dashed) {
      int covered = 0, samples = 0;
      for (std::size_t i = 0; i < projected.size(); i += 16) {
        ++samples;
        const auto rgb = test::rgb_at(image, static_cast<int>(projected[i].x()),
                                      static_cast<int>(projected[i].y()));
        if (rgb[2] > 150 && rgb[0] < 100 && rgb[1] < 100) ++covered;
      }
      CHECK(covered == samples);
    }
  }
}
