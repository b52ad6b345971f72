// Camera geometry, the CGAL sphere mesh, colour maps and PNG writing: no GL needed.
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <Eigen/Geometry>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"
#include "render/sphere_mesh.hpp"

using namespace riemlab;

TEST_CASE("project and unproject are inverse, in perspective and orthographic") {
  for (const bool ortho : {false, true}) {
    for (const double elevation : {-90.0, -30.0, 0.0, 45.0, 90.0}) {
      render::Camera camera;
      camera.orthographic = ortho;
      camera.elevation_deg = elevation;
      camera.azimuth_deg = 70.0;
      camera.target = Eigen::Vector3d(0.1, 0.2, -0.1);
      const render::Viewport viewport{640, 480};
      const Eigen::Vector3d p(0.3, -0.4, 0.5);
      const auto pixel = camera.project(p, viewport);
      REQUIRE(pixel);
      const render::Ray ray = camera.unproject(*pixel, viewport);
      // p lies on the ray through its own pixel.
      const Eigen::Vector3d d = p - ray.origin;
      INFO("ortho " << ortho << " elevation " << elevation);
      CHECK((d - d.dot(ray.direction) * ray.direction).norm() < 1e-9);
      CHECK(d.dot(ray.direction) > 0.0);
      // The target projects to the centre of the viewport.
      const auto centre = camera.project(camera.target, viewport);
      CHECK(std::abs(centre->x() - 320.0) < 1e-9);
      CHECK(std::abs(centre->y() - 240.0) < 1e-9);
    }
  }
}

TEST_CASE("world z points up on the screen, and azimuth turns about z") {
  render::Camera camera;
  camera.elevation_deg = 0.0;
  camera.azimuth_deg = 0.0;  // eye on +x, looking at the origin
  const render::Viewport viewport{100, 100};
  CHECK(camera.project({0, 0, 0.5}, viewport)->y() < 50.0);  // above the centre
  CHECK(camera.project({0, 0.5, 0}, viewport)->x() > 50.0);  // +y to the right
  CHECK(camera.eye().isApprox(Eigen::Vector3d(camera.distance, 0, 0)));
}

TEST_CASE("sphere meshes are unit, closed, outward and deterministic") {
  for (int levels = 0; levels <= 4; ++levels) {
    const render::SphereMesh mesh = render::make_sphere_mesh(levels);
    INFO("levels " << levels);
    CHECK(mesh.triangles.size() == 20u * (1u << (2 * levels)));
    CHECK(mesh.positions.size() == mesh.triangles.size() / 2 + 2);  // Euler: V - E + F = 2
    for (const auto& p : mesh.positions) CHECK(std::abs(p.norm() - 1.0f) < 1e-6f);
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3f a = mesh.positions[t[0]], b = mesh.positions[t[1]],
                            c = mesh.positions[t[2]];
      CHECK((b - a).cross(c - a).dot(a + b + c) > 0.0f);  // counter-clockwise from outside
    }
    const render::SphereMesh again = render::make_sphere_mesh(levels);
    CHECK(again.positions == mesh.positions);
    CHECK(again.triangles == mesh.triangles);
  }
  CHECK_THROWS_AS(render::make_sphere_mesh(-1), std::invalid_argument);
}

TEST_CASE("the paper's colour map runs blue to red, viridis dark purple to yellow") {
  using render::Colormap;
  const Eigen::Vector3f low = render::colormap(Colormap::paper, 0.0f);
  const Eigen::Vector3f high = render::colormap(Colormap::paper, 1.0f);
  CHECK(low.z() > 0.4f);
  CHECK(low.x() == 0.0f);
  CHECK(high.x() > 0.4f);
  CHECK(high.z() == 0.0f);
  const Eigen::Vector3f mid = render::colormap(Colormap::paper, 0.5f);
  CHECK(mid.y() == 1.0f);
  // Viridis: lightness increases monotonically.
  float previous = -1.0f;
  for (int i = 0; i <= 64; ++i) {
    const Eigen::Vector3f c = render::colormap(Colormap::viridis, i / 64.0f);
    const float luma = 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
    CHECK(luma > previous);
    previous = luma;
  }
  CHECK(render::colormap(Colormap::viridis, 1.0f).isApprox(Eigen::Vector3f(0.993f, 0.906f, 0.144f)));
}

// The time this takes is measured in bench/bench_io.cpp (BM_Io_WritePng1024), not asserted here.
TEST_CASE("PNG files are written atomically and read back identical") {
  render::Image image{1024, 1024, std::vector<std::uint8_t>(1024 * 1024 * 4)};
  for (int y = 0; y < 1024; ++y) {
    for (int x = 0; x < 1024; ++x) {
      std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * 1024 + x) * 4;
      // Like a rendered heatmap: a smoothly shaded disc on a white background.
      const double r = std::hypot(x - 512.0, y - 512.0);
      p[0] = static_cast<std::uint8_t>(r < 400 ? 128 + 127 * std::sin(x * 0.01) : 255);
      p[1] = static_cast<std::uint8_t>(r < 400 ? 128 + 127 * std::cos(y * 0.013) : 255);
      p[2] = static_cast<std::uint8_t>(r < 400 ? 255 * (1.0 - r / 400.0) : 255);
      p[3] = 255;
    }
  }
  const auto dir = std::filesystem::temp_directory_path() /
                   ("riemlab_render_test_png_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.png";
  for (int i = 0; i < 2; ++i) render::write_png(path, image);  // new, then replaced
  int w = 0, h = 0, n = 0;
  unsigned char* back = stbi_load(path.c_str(), &w, &h, &n, 4);
  REQUIRE(back != nullptr);
  CHECK(w == 1024);
  CHECK(h == 1024);
  CHECK(std::equal(image.rgba.begin(), image.rgba.end(), back));
  stbi_image_free(back);
  // No temporary file is left beside it.
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
  std::filesystem::remove_all(dir);
  // An error names the output (not a temporary file) and the reason.
  CHECK_THROWS_WITH(render::write_png("/no/such/dir/x.png", image),
                    "cannot write /no/such/dir/x.png: No such file or directory");
}
