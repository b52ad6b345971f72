// The defects of issue 13, each held by a check that fails if it returns: what Figs. 2b, 3a, 3b
// and 4b must let a reader see, how every figure is framed and titled, and the convergence table.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scenes/figures/convergence.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"
#include "render/label_layout.hpp"
#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;
using riemlab::test::to_matrix;
using riemlab::test::vec;

namespace {

Eigen::Vector3d point(const json::Value& v) { return vec<3>(v); }

std::vector<Gaussian<S2>> gaussians_of(const json::Value& numbers) {
  std::vector<Gaussian<S2>> out;
  for (const json::Value& g : numbers["gaussians"].as_array())
    out.emplace_back(point(g["mean"]), Eigen::Matrix2d(to_matrix(g["covariance"])));
  return out;
}

// The panel's fitted scene and camera at the test size.
render::Scene fitted_panel(const Rendered& r, int panel) {
  const int count = static_cast<int>(r.figure.panels.size());
  const PanelRect rect = panel_rect(count, panel, r.width(), r.height());
  return fitted_for(r.figure.panels[panel], rect.viewport, r.height());
}

// Angle (degrees) between a point of S^2 and the direction towards the eye.
double angle_from_view(const render::Camera& camera, const Eigen::Vector3d& x) {
  const Eigen::Vector3d to_eye = (camera.eye() - camera.target).normalized();
  return std::acos(std::clamp(x.normalized().dot(to_eye), -1.0, 1.0)) * 180.0 / M_PI;
}

// The visible disc of the sphere in a panel: its projected centre and radius (pixels).
std::pair<Eigen::Vector2d, double> sphere_disc(const render::Scene& scene, const render::Viewport& viewport) {
  const Eigen::Vector2d centre = *scene.camera.project(Eigen::Vector3d::Zero(), viewport);
  double radius = 0.0;
  for (int k = 0; k < 360; ++k) {
    // Points of the silhouette: where the view ray grazes the sphere.
    const Eigen::Vector3d eye = scene.camera.eye();
    const double d = eye.norm();
    const Eigen::Vector3d axis = eye / d;
    const Eigen::Vector3d u = (scene.camera.right() - scene.camera.right().dot(axis) * axis).normalized();
    const Eigen::Vector3d w = axis.cross(u);
    const double a = 2.0 * M_PI * k / 360.0;
    const Eigen::Vector3d dir = std::cos(a) * u + std::sin(a) * w;
    const Eigen::Vector3d rim = axis / d + std::sqrt(1.0 - 1.0 / (d * d)) * dir;
    radius = std::max(radius, (*scene.camera.project(rim, viewport) - centre).norm());
  }
  return {centre, radius};
}

}  // namespace

// ---- Fig. 3a: where the approximation departs from eq. (12) is visible ----

TEST_CASE("fig3a: the colour range spends its colours where the Gaussians are", "[figures][defects]") {
  const Rendered& r = rendered("fig3a");
  const json::Value& n = r.figure.numbers;
  const std::vector<Gaussian<S2>> gs = gaussians_of(n);
  const Eigen::Vector2d range = vec<2>(n["heatmap_range"]);
  const double span = range[1] - range[0];
  // Before: from the sphere's median (-36.5) to its maximum: 35 units, everything near the
  // Gaussians one red. Now every point of the Gaussians' 1-sigma ellipses is inside the range, above
  // its bottom tenth, and the range is much narrower than the sphere's.
  for (const Gaussian<S2>& g : gs)
    for (const Eigen::Vector3f& x : sphere_ellipse(g, 1.0)) {
      const double l = product_log_likelihood<S2>(gs, x.cast<double>().normalized());
      CHECK(l > range[0] + 0.05 * span);
      CHECK(l <= range[1] + 1e-9);
    }
  CHECK(span < 0.6 * (n["true_log_likelihood"]["sphere_max"].number() - n["true_log_likelihood"]["sphere_min"].number()));
  // And the picture's colours vary there: the visible disc is not mostly one colour.
  const render::FloatImage field = renderer().field_values(r.figure, 0, r.width(), r.height());
  int inside = 0, saturated = 0;
  for (float v : field.values)
    if (std::isfinite(v)) {
      ++inside;
      saturated += v >= range[1] - 0.02 * span;
    }
  CHECK(saturated < 0.05 * inside);
}

TEST_CASE("fig3a: contours of both log-likelihoods show where the approximation departs", "[figures][defects]") {
  const Rendered& r = rendered("fig3a");
  const json::Value& d = r.figure.numbers["contours"]["departures"];
  REQUIRE(d.size() >= 4);
  // Near the mode the true contour is the approximation's ellipse; further out it leaves it by
  // more than a line's width (0.02 rad is ~3 pixels at 1024).
  CHECK(d.at(0)["largest_distance_rad"].number() < 0.02);
  CHECK(d.at(d.size() - 1)["largest_distance_rad"].number() > 0.05);
  // Both sets are drawn on both spheres: solid dark lines and dashed white ones.
  for (const render::Scene& panel : r.figure.panels) {
    int solid = 0, dashed = 0;
    for (const render::Polyline& l : panel.polylines) {
      solid += !l.dashed && l.color.x() < 0.1f && l.points.size() > 20;
      dashed += l.dashed && l.color.x() > 0.9f && l.color.y() > 0.9f;
    }
    CHECK(solid >= static_cast<int>(d.size()));
    CHECK(dashed >= static_cast<int>(d.size()));
  }
}

// ---- Fig. 3b: both means, both modes and the saddle visible; contours through the saddle ----

TEST_CASE("fig3b: both means, both modes and the saddle are on the visible side, away from the limb",
          "[figures][defects]") {
  const Rendered& r = rendered("fig3b");
  const json::Value& n = r.figure.numbers;
  std::vector<Eigen::Vector3d> points;
  for (const json::Value& g : n["gaussians"].as_array()) points.push_back(point(g["mean"]));
  std::vector<Eigen::Vector3d> modes, saddles;
  for (const json::Value& m : n["true_stationary_points"]["modes"].as_array()) modes.push_back(point(m["point"]));
  for (const json::Value& s : n["true_stationary_points"]["saddles"].as_array()) saddles.push_back(point(s["point"]));
  REQUIRE(modes.size() == 2);
  REQUIRE(saddles.size() == 1);
  points.insert(points.end(), modes.begin(), modes.end());
  points.push_back(saddles.front());
  for (int panel : {0, 1}) {
    const render::Scene scene = fitted_panel(r, panel);
    for (const Eigen::Vector3d& x : points) {
      INFO("panel " << panel << ", point " << x.transpose());
      CHECK(render::point_visible(scene, scene.camera, x));
      CHECK(angle_from_view(scene.camera, x) < 62.0);  // not foreshortened at the limb
    }
  }
  // No note that a mean is on the far side.
  for (const render::Label& l : r.figure.panels[0].labels) CHECK(l.text.find("far side") == std::string::npos);
  // The saddle is a real one between the modes, clearly lower.
  double mode_value = -std::numeric_limits<double>::infinity();
  for (const json::Value& m : n["true_stationary_points"]["modes"].as_array())
    mode_value = std::max(mode_value, m["log_likelihood"].number());
  CHECK(n["saddle_contour_level"].number() < mode_value - 0.3);
}

TEST_CASE("fig3b: a contour passes through the saddle, whose marker clears the Gaussians' ellipses",
          "[figures][defects]") {
  const Rendered& r = rendered("fig3b");
  const render::Scene scene = fitted_panel(r, 0);
  const render::Viewport viewport = panel_rect(2, 0, r.width(), r.height()).viewport;
  Eigen::Vector3d saddle = Eigen::Vector3d::Zero();
  for (const json::Value& s : r.figure.numbers["gauss_newton_starts"].as_array())
    if (s["kind"].string() == "saddle") saddle = point(s["converged_to"]);
  const Eigen::Vector2d at = *scene.camera.project(saddle, viewport);
  double nearest_purple = 1e9, nearest_black = 1e9;
  float diamond = 0.0f;
  for (const render::Marker& m : scene.markers)
    if (m.shape == render::MarkerShape::diamond) diamond = std::max(diamond, 0.5f * m.size);
  REQUIRE(diamond > 0.0f);
  for (const render::Polyline& l : scene.polylines)
    for (const Eigen::Vector3f& p : l.points) {
      if (!render::point_visible(scene, scene.camera, p.cast<double>())) continue;
      const double d = (*scene.camera.project(p.cast<double>(), viewport) - at).norm();
      const bool purple = (l.color - palette::purple).head<3>().norm() < 1e-3;
      const bool ellipse = !l.dashed && l.closed && l.width >= 0.9f && (l.color - palette::black).head<3>().norm() < 1e-3;
      if (purple) nearest_purple = std::min(nearest_purple, d);
      if (ellipse) nearest_black = std::min(nearest_black, d);
    }
  CHECK(nearest_purple < 1.5);                   // the saddle contour goes through it
  CHECK(nearest_black > diamond + 2.0);          // the diamond overlaps no Gaussian's ellipse
}

// ---- Fig. 4b: the transport turns the covariance visibly ----

TEST_CASE("fig4b: the transport from b to mu_A,b turns the covariance by tens of degrees, ghost drawn",
          "[figures][defects]") {
  const Rendered& r = rendered("fig4b");
  const json::Value& n = r.figure.numbers;
  const double angle = std::abs(n["transport_angle_deg"].number());
  CHECK(angle > 20.0);
  const Eigen::Matrix2d t = to_matrix(n["transport_b_to_mean"]);
  CHECK(std::abs(std::atan2(t(1, 0), t(0, 0)) * 180.0 / M_PI) == Approx(angle).margin(1e-9));
  // The ghost is the untransported covariance at the moved mean: A Sigma A^T unchanged.
  CHECK((to_matrix(n["untransported_covariance_at_moved_mean"]) - to_matrix(n["rotated_gaussian"]["covariance"])).norm() < 1e-12);
  // Its major axis and the transported one's differ by the transport angle (anisotropic enough to see).
  const auto major = [](const Eigen::Matrix2d& c) {
    return Eigen::Vector2d(symmetric_eigen<2>(c).vectors.col(1));
  };
  const Eigen::Matrix2d moved = to_matrix(n["moved_gaussian"]["covariance"]);
  const double between = std::acos(std::abs(major(moved).dot(major(to_matrix(n["rotated_gaussian"]["covariance"]))))) * 180.0 / M_PI;
  CHECK(between == Approx(std::min(angle, 180.0 - angle)).margin(1e-6));
  const Eigen::Vector2d eig = symmetric_eigen<2>(moved).values;
  CHECK(eig[1] > 3.0 * eig[0]);
  // Drawn: a dark dashed ellipse around mu_A,b besides the red one.
  int ghost = 0;
  for (const render::Polyline& l : r.figure.panels[0].polylines)
    ghost += l.dashed && l.closed && (l.color - palette::dark_gray).head<3>().norm() < 1e-3;
  CHECK(ghost >= 1);
}

// ---- Fig. 2b: the misaligned vector is visible ----

TEST_CASE("fig2b: the same-coordinates vector stands out against the sphere", "[figures][defects]") {
  const Rendered& r = rendered("fig2b");
  const json::Value& n = r.figure.numbers;
  const Eigen::Vector3d h = point(n["h"]);
  const Eigen::Vector3d tip = h + to_matrix(n["basis_at_h"]) * vec<2>(n["p"]);
  // Its colour is far from the sphere's (it was light gray on gray before).
  const render::Color sphere = render::SphereSurface{}.color;
  CHECK((palette::dark_gray - sphere).head<3>().norm() > 0.8f);
  const Eigen::Vector2d at = project(r, 0, tip);
  CHECK(nearest_colour_distance(r.image, at, palette::dark_gray, 2) < 40);
}

// ---- framing and titles ----

TEST_CASE("every figure has its own aspect, one title style, and spheres that fill their panels",
          "[figures][defects]") {
  for (const FigureEntry& entry : registry()) {
    const Figure f = build(entry.name);
    INFO(entry.name);
    // Two panels: 2:1 (each panel square).
    if (f.panels.size() == 2) CHECK(f.aspect == Approx(2.0));
    CHECK(f.aspect >= 1.0);
    // The title, "Fig. 3a: ...", top left of the first panel, in one size.
    const std::string prefix =
        entry.beyond_paper ? std::string("Beyond the paper: ") : "Fig. " + std::string(entry.name).substr(3) + ": ";
    bool titled = false;
    for (const render::Label& l : f.panels[0].labels)
      titled = titled || (l.text.rfind(prefix, 0) == 0 && l.size == style::kTitleSize);
    CHECK(titled);
    // A sphere fills most of its panel's height (it was a third before).
    const int height = 1024, width = static_cast<int>(std::lround(height * f.aspect));
    for (std::size_t i = 0; i < f.panels.size(); ++i) {
      if (!f.panels[i].sphere.visible) continue;
      const PanelRect rect = panel_rect(static_cast<int>(f.panels.size()), static_cast<int>(i), width, height);
      const render::Scene scene = fitted_for(f.panels[i], rect.viewport, height);
      const auto [centre, radius] = sphere_disc(scene, rect.viewport);
      CHECK(2.0 * radius > 0.66 * height);
      CHECK(centre.y() + radius < height);
      CHECK(centre.y() - radius > 60.0);  // below the title
    }
  }
}

TEST_CASE("the drawn pictures leave no wide empty margins", "[figures][defects]") {
  for (const FigureEntry& entry : registry()) {
    const Rendered& r = rendered(std::string(entry.name));
    INFO(entry.name);
    int x0 = r.width(), x1 = 0, y0 = r.height(), y1 = 0;
    for (int y = 0; y < r.height(); ++y)
      for (int x = 0; x < r.width(); ++x)
        if (!is_white(r.image, x, y, 8)) {
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
          y0 = std::min(y0, y);
          y1 = std::max(y1, y);
        }
    CHECK(x1 - x0 > 0.8 * r.width());
    CHECK(y1 - y0 > 0.8 * r.height());
  }
}

// ---- the convergence claim ----

TEST_CASE("the convergence table covers every iterative operation and explains what is outside 2-5",
          "[figures][defects][convergence]") {
  std::vector<Figure> figures;
  for (const FigureEntry& entry : registry()) figures.push_back(build(entry.name));
  const json::Value table = convergence_json(figures);
  std::vector<std::string> operations;
  for (const json::Value& row : table["rows"].as_array()) {
    INFO(row["figure"].string() << " " << row["operation"].string() << ": " << row["what"].string());
    CHECK(row["runs"].integer() > 0);
    CHECK(row["converged"].integer() == row["runs"].integer());
    if (!row["all_within_2_to_5"].as_bool()) CHECK(!row["note"].string().empty());
    operations.push_back(row["operation"].string());
  }
  for (const char* op : {"MLE", "conditioning", "product", "GMR", "EM"})
    CHECK(std::count(operations.begin(), operations.end(), op) > 0);
  // Per figure: the ones that run iterative operations record them.
  for (const Figure& f : figures) {
    INFO(f.name);
    const bool iterative = f.name == "fig3a" || f.name == "fig3b" || f.name == "fig5a" || f.name == "fig5c" ||
                           f.name == "fig6" || f.name == "fig7" || f.name == "fig8a" || f.name == "fig8b" ||
                           f.name == "fig9" || f.name == "s2_tracking" || f.name == "spd_gmr";
    CHECK(f.convergence.empty() != iterative);
    // Beyond the paper: recorded in the figure, left out of the table of the paper's claim.
    if (find_figure(f.name)->beyond_paper)
      for (const json::Value& row : table["rows"].as_array()) CHECK(row["figure"].string() != f.name);
  }
  // The table is drawn, as a chart.
  const Figure chart = convergence_figure(figures);
  CHECK(chart.name == "convergence");
  CHECK(chart.panels.size() == 1);
  CHECK(chart.numbers["rows"].size() == table["rows"].size());
}
