// The heatmap's baked field (render/field_grid.hpp): the cube map's coordinates, the bake against
// the field term by term, and what is drawn against the engine, pixel by pixel, within the stated
// bound: the bilinear interpolation error for the texel size and the field's curvature
// (FieldGrid::interpolation_bound), plus the rounding of single-precision values, terms and hit
// points. Random pixels, pixels next to the limb and pixels next to the means; the antipodes of
// the means, where the field is not smooth, are left out.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>

#include "scenes/scene_file.hpp"
#include "render/field_grid.hpp"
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
    {"name": "south", "mean": [0.0, 0.0, -1.0], "covariance": [[0.3, 0.0], [0.0, 0.2]]},
    {"name": "narrow", "mean": [-0.6, 0.64, 0.48], "covariance": [[0.004, 0.001], [0.001, 0.002]]}
  ],
  "sphere": {"heatmap": FIELD}
})";

scenes::SceneFile scene_with(const std::string& field) {
  std::string s = kScene;
  s.replace(s.find("FIELD"), 5, field);
  return scenes::parse_scene(s, "field-grid-test.json");
}

constexpr double kFloat = 0x1p-24;  // unit roundoff of float

// Largest angle between x and the antipode of any of the field's means.
double angle_to_antipodes(const render::SphereField& field, const Eigen::Vector3d& x) {
  double nearest = std::numbers::pi;
  for (const render::FieldTerm& t : field.terms) {
    const Eigen::Vector3d antipode = -t.rotation.col(2).cast<double>().normalized();
    nearest = std::min(nearest, std::acos(std::clamp(x.dot(antipode), -1.0, 1.0)));
  }
  return nearest;
}

// |grad f| on the sphere at x, by central differences of the engine's field.
double gradient_norm(const scenes::SphereFieldModel& model, const Eigen::Vector3d& x) {
  const Eigen::Vector3d u = x.unitOrthogonal(), v = x.cross(u);
  const double h = 1e-6;
  const auto f = [&](const Eigen::Vector3d& d) { return model.value((x + h * d).normalized()); };
  return std::hypot(f(u) - f(-u), f(v) - f(-v)) / (2.0 * h);
}

}  // namespace

TEST_CASE("cube map coordinates follow GL's face table and invert", "[render][field]") {
  const render::CubeCoordinate px = render::cube_coordinate({1.0, 0.0, -0.5});
  CHECK(px.face == 0);
  CHECK(px.s == Approx(0.75));  // +X: sc = -r_z
  CHECK(px.t == Approx(0.5));
  const render::CubeCoordinate ny = render::cube_coordinate({0.25, -1.0, 0.5});
  CHECK(ny.face == 3);
  CHECK(ny.s == Approx(0.625));  // -Y: sc = r_x
  CHECK(ny.t == Approx(0.25));   // tc = -r_z
  const render::CubeCoordinate nz = render::cube_coordinate({0.5, 0.5, -1.0});
  CHECK(nz.face == 5);
  CHECK(nz.s == Approx(0.25));  // -Z: sc = -r_x
  CHECK(nz.t == Approx(0.25));  // tc = -r_y
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d x = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const render::CubeCoordinate c = render::cube_coordinate(x);
    REQUIRE(c.s >= 0.0);
    REQUIRE(c.s <= 1.0);
    REQUIRE(c.t >= 0.0);
    REQUIRE(c.t <= 1.0);
    CHECK((render::cube_direction(c.face, c.s, c.t) - x).norm() < 1e-14);
  }
  CHECK_THROWS_WITH(render::cube_direction(6, 0.5, 0.5), Catch::Contains("no face 6"));
}

TEST_CASE("the bake holds the field at every texel centre, for any number of threads", "[render][field]") {
  for (const char* field : {R"({"field": "product", "gaussians": ["a", "b", "c"]})",
                            R"({"field": "mixture", "gaussians": ["a", "south", "narrow"], "weights": [1, 2, 3]})"}) {
    INFO(field);
    const scenes::SceneFile file = scene_with(field);
    const render::SphereField& f = file.scene.sphere.heatmap->field;
    const int n = 64;
    const render::FieldGrid one = render::bake_field(f, n, 1);
    const render::FieldGrid two = render::bake_field(f, n, 2);
    REQUIRE(one.values.size() == static_cast<std::size_t>(6 * (n + 2) * (n + 2)));  // aprons
    CHECK(one.values == two.values);  // bit for bit
    double worst = 0.0, worst_engine = 0.0;
    for (int face = 0; face < 6; ++face) {
      for (int j = -1; j <= n; ++j) {
        for (int i = -1; i <= n; ++i) {
          const Eigen::Vector3d x = render::cube_direction(face, (i + 0.5) / n, (j + 0.5) / n);
          const double expected = render::field_value(f, x);
          const double got = one.at(face, i, j);
          worst = std::max(worst, std::abs(got - expected) / (kFloat * (1.0 + std::abs(expected))));
          // Against the engine's own Gaussians (double), the single-precision terms' rounding.
          if (angle_to_antipodes(f, x) > 0.05) {
            const double engine = file.field->value(x);
            worst_engine = std::max(worst_engine, std::abs(got - engine) / (1.0 + std::abs(engine)));
          }
        }
      }
    }
    CHECK(worst <= 1.01);  // the float rounding of the stored value, nothing else
    CHECK(worst_engine < 1e-5);
  }
}

TEST_CASE("a bad bake is refused with the value named", "[render][field]") {
  render::SphereField f;
  CHECK_THROWS_WITH(render::bake_field(f, 1), Catch::Contains("got 1"));
  f.terms.resize(render::kMaxFieldTerms + 1);
  CHECK_THROWS_WITH(render::bake_field(f), Catch::Contains("got 17"));
}

TEST_CASE("a mean's antipode on a texel centre bakes a finite value", "[render][field]") {
  // The mean at -(the direction of texel (3, 5) of face +Y): that texel centre is on the cut locus.
  const int n = 16;
  const Eigen::Vector3d centre = render::cube_direction(2, 3.5 / n, 5.5 / n);
  const Gaussian<Sphere2> g(-centre, Eigen::Matrix2d{{0.1, 0.02}, {0.02, 0.05}});
  render::SphereField f;
  render::FieldTerm t;
  t.rotation = Sphere2::rotation_from_origin(g.mean()).cast<float>();
  t.precision = g.precision().cast<float>();
  t.constant = static_cast<float>(g.log_normalizer());
  f.terms.push_back(t);
  const render::FieldGrid grid = render::bake_field(f, n, 1);
  for (float v : grid.values) REQUIRE(std::isfinite(v));
  CHECK(grid.at(2, 3, 5) == Approx(render::field_value(f, centre)).epsilon(1e-6));
}

TEST_CASE("the drawn heatmap is the engine's field within the stated bound", "[render][field]") {
  for (const char* field : {R"({"field": "product", "gaussians": ["a", "b", "c"]})",
                            R"({"field": "mixture", "gaussians": ["a", "south", "narrow"], "weights": [1, 2, 3]})",
                            R"({"field": "gaussian", "gaussians": ["narrow"]})"}) {
    INFO(field);
    const scenes::SceneFile file = scene_with(field);
    const render::Camera& camera = file.scene.camera;
    const render::SphereField& f = file.scene.sphere.heatmap->field;
    auto& context = test::gl_context();
    render::Renderer renderer(context.gl());
    const render::Viewport viewport{640, 480};
    render::OffscreenTarget target(context.gl(), {viewport.width, viewport.height, 1,
                                                  render::TargetFormat::r32f});
    renderer.draw_field_values(file.scene, camera, viewport);
    const render::FloatImage values = target.read_float();
    const render::FieldGrid& grid = renderer.field_grid(f);

    int checked[3] = {0, 0, 0};  // random, limb, near a mean
    double worst_ratio = 0.0, worst_error = 0.0;
    const auto check_pixel = [&](int x, int y, int kind) {
      if (x < 0 || y < 0 || x >= viewport.width || y >= viewport.height) return;
      const render::Ray ray = camera.unproject({x + 0.5, y + 0.5}, viewport);
      const auto hit = render::intersect_sphere(ray);
      if (!hit) return;
      const Eigen::Vector3d p = hit->normalized();
      const double grazing = std::abs(p.dot(ray.direction));  // cos of the angle of incidence
      if (grazing < 0.02) return;  // the hit point itself is ill-conditioned at the very rim
      if (angle_to_antipodes(f, p) < 0.05) return;  // the field is not smooth there
      const double got = values.at(x, y);
      REQUIRE(std::isfinite(got));
      const double engine = file.field->value(p);
      // The stated bound: interpolation (texel size x curvature), the stored float, the terms'
      // float rounding (1e-5 relative, measured above), and the float hit point (its error grows
      // as 1 / cos towards the limb) times the field's slope.
      const double bound = grid.interpolation_bound(p) + 2.0 * kFloat * std::abs(engine) +
                           1e-5 * (1.0 + std::abs(engine)) +
                           gradient_norm(*file.field, p) * 4e-6 / grazing;
      const double error = std::abs(got - engine);
      worst_ratio = std::max(worst_ratio, error / bound);
      worst_error = std::max(worst_error, error);
      CHECK(error <= bound);
      ++checked[kind];
    };
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> px(0, viewport.width - 1), py(0, viewport.height - 1);
    for (int i = 0; i < 3000; ++i) check_pixel(px(rng), py(rng), 0);
    // Near the limb: along rays just inside the silhouette circle, all around it.
    const Eigen::Vector3d eye = camera.eye();
    const double d = eye.norm();
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    // Sphere points at angle beta from the eye's direction w, just inside the silhouette circle
    // (beta = acos(1/d) there).
    std::uniform_real_distribution<double> inside(0.002, 0.25);
    const double limb = std::acos(1.0 / d);
    const Eigen::Vector3d w = eye / d, u = w.unitOrthogonal(), v = w.cross(u);
    for (int i = 0; i < 1500; ++i) {
      const double beta = limb - inside(rng), a = angle(rng);
      const Eigen::Vector3d p = std::cos(beta) * w + std::sin(beta) * (std::cos(a) * u + std::sin(a) * v);
      if (const auto pixel = camera.project(p, viewport)) {
        check_pixel(static_cast<int>(pixel->x()), static_cast<int>(pixel->y()), 1);
      }
    }
    // Near the means, within 0.2 rad of each.
    std::normal_distribution<double> offset(0.0, 0.08);
    for (const render::FieldTerm& t : f.terms) {
      const Eigen::Vector3d mu = t.rotation.col(2).cast<double>().normalized();
      for (int i = 0; i < 400; ++i) {
        const Eigen::Vector3d p = (mu + Eigen::Vector3d(offset(rng), offset(rng), offset(rng))).normalized();
        if (p.dot(eye - p) <= 0.0) continue;  // on the far side
        if (const auto pixel = camera.project(p, viewport)) {
          check_pixel(static_cast<int>(pixel->x()), static_cast<int>(pixel->y()), 2);
        }
      }
    }
    INFO("largest error " << worst_error << ", largest error / bound " << worst_ratio
                          << "; pixels: random " << checked[0] << ", limb " << checked[1]
                          << ", near means " << checked[2]);
    CHECK(checked[0] > 800);
    CHECK(checked[1] > 500);
    CHECK(checked[2] > 200);
    WARN("largest error " << worst_error << ", largest error / bound " << worst_ratio);
  }
}

TEST_CASE("a field is baked once and kept while it is drawn again", "[render][field]") {
  scenes::SceneFile file = scene_with(R"({"field": "product", "gaussians": ["a", "b", "c"]})");
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  render::OffscreenTarget target(context.gl(), {64, 64, 1});
  renderer.draw(file.scene, file.scene.camera, {64, 64});
  file.scene.camera.azimuth_deg += 30.0;  // orbiting does not bake
  renderer.draw(file.scene, file.scene.camera, {64, 64});
  CHECK(renderer.bakes() == 1);
  render::Scene edited = file.scene;
  edited.sphere.heatmap->field.terms[0].constant += 1.0f;  // an edit does
  renderer.draw(edited, edited.camera, {64, 64});
  CHECK(renderer.bakes() == 2);
  renderer.draw(file.scene, file.scene.camera, {64, 64});  // both are kept
  renderer.draw(edited, edited.camera, {64, 64});
  CHECK(renderer.bakes() == 2);
}

TEST_CASE("while interactive a new field is baked as a draft, at rest in full", "[render][field]") {
  scenes::SceneFile file = scene_with(R"({"field": "product", "gaussians": ["a", "b", "c"]})");
  auto& context = test::gl_context();
  const render::Viewport viewport{256, 256};
  render::OffscreenTarget target(context.gl(), {viewport.width, viewport.height, 1});
  render::Renderer renderer(context.gl());
  renderer.draw(file.scene, file.scene.camera, viewport);
  const render::Image full = target.read_rgba();

  renderer.set_interactive(true);
  renderer.draw(file.scene, file.scene.camera, viewport);  // baked in full already: kept
  CHECK(renderer.bakes() == 1);
  CHECK(target.read_rgba().rgba == full.rgba);
  render::Scene edited = file.scene;
  edited.sphere.heatmap->field.terms[0].constant += 1.0f;
  renderer.draw(edited, edited.camera, viewport);  // a drag's edit: a draft
  CHECK(renderer.bakes() == 2);
  CHECK(renderer.field_grid(edited.sphere.heatmap->field).face_size == render::kDraftFieldFaceSize);
  renderer.set_interactive(false);
  renderer.draw(edited, edited.camera, viewport);  // at rest: in full
  CHECK(renderer.bakes() == 3);
  CHECK(renderer.field_grid(edited.sphere.heatmap->field).face_size == render::kFieldFaceSize);

  // A draft looks like the full bake: the same colours but for a few pixels of the contours.
  render::Renderer drafting(context.gl());
  drafting.set_interactive(true);
  drafting.draw(file.scene, file.scene.camera, viewport);
  const render::Image draft = target.read_rgba();
  REQUIRE(draft.rgba.size() == full.rgba.size());
  double sum = 0.0;
  int far_off = 0;
  for (std::size_t i = 0; i < full.rgba.size(); ++i) {
    const int d = std::abs(int{draft.rgba[i]} - int{full.rgba[i]});
    sum += d;
    far_off += d > 24;
  }
  const double mean = sum / static_cast<double>(full.rgba.size());
  WARN("draft against full: mean channel difference " << mean << ", channels off by more than 24: "
                                                         << far_off);
  CHECK(draft.rgba != full.rgba);  // it is a draft
  CHECK(mean < 0.05);  // measured 0.003 at 256 x 256
  CHECK(far_off < static_cast<int>(full.rgba.size() / 2000));
}

TEST_CASE("contour lines are drawn where the field crosses its levels", "[render][field]") {
  scenes::SceneFile file = scene_with(R"({"field": "gaussian", "gaussians": ["c"], "colorbar": false, "range": [-12, 2]})");
  file.scene.markers.clear();
  file.scene.polylines.clear();
  file.scene.tangent_planes.clear();
  render::Heatmap& heatmap = *file.scene.sphere.heatmap;
  auto& context = test::gl_context();
  render::Renderer renderer(context.gl());
  const render::Viewport viewport{320, 320};
  render::OffscreenTarget colour(context.gl(), {viewport.width, viewport.height, 1});
  renderer.draw(file.scene, file.scene.camera, viewport);
  const render::Image plain = colour.read_rgba();
  heatmap.contour_levels = 6;  // levels at -10, -8, ..., 0
  heatmap.contour_color = render::rgba(0.0f, 0.0f, 0.0f, 1.0f);
  heatmap.contour_width = 2.0f;
  renderer.draw(file.scene, file.scene.camera, viewport);
  const render::Image lined = colour.read_rgba();
  render::OffscreenTarget floats(context.gl(), {viewport.width, viewport.height, 1,
                                                render::TargetFormat::r32f});
  renderer.draw_field_values(file.scene, file.scene.camera, viewport);
  const render::FloatImage values = floats.read_float();
  int on_line = 0, dark_on_line = 0, off_line = 0, changed_off_line = 0;
  for (int y = 1; y + 1 < viewport.height; ++y) {
    for (int x = 1; x + 1 < viewport.width; ++x) {
      const float v = values.at(x, y);
      if (!std::isfinite(v) || !std::isfinite(values.at(x + 1, y)) || !std::isfinite(values.at(x, y + 1)))
        continue;
      const double slope = std::abs(values.at(x + 1, y) - v) + std::abs(values.at(x, y + 1) - v);
      if (slope < 1e-3) continue;
      const double k = (v - heatmap.low) / (heatmap.high - heatmap.low) * 7.0;
      const double nearest = std::clamp(std::round(k), 1.0, 6.0);
      const double pixels = std::abs(k - nearest) / (slope / (heatmap.high - heatmap.low) * 7.0);
      const auto dark = [&](const render::Image& im) {
        const std::uint8_t* p = im.pixel(x, y);
        return p[0] + p[1] + p[2] < 60;
      };
      if (pixels < 0.3) {
        ++on_line;
        dark_on_line += dark(lined);
      } else if (pixels > 3.0) {
        ++off_line;
        changed_off_line += std::memcmp(plain.pixel(x, y), lined.pixel(x, y), 3) != 0;
      }
    }
  }
  INFO("on the lines " << on_line << " (" << dark_on_line << " dark), off them " << off_line
                       << " (" << changed_off_line << " changed)");
  REQUIRE(on_line > 100);
  CHECK(dark_on_line > 0.9 * on_line);
  CHECK(changed_off_line < 0.01 * off_line);
}
