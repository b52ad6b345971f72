// The figures beyond the paper (docs/figures.md, "Beyond the paper"), checked as the paper's
// are: what the caption claims, in the numbers and in the picture.
//   s2_tracking  a batch LQR on S^2 (engine/control/tracking.hpp) tracking GMR's N(x | t): the
//                trajectory stays on the sphere, starts at the start point, approaches the
//                reference as its precision demands; drawn where the numbers put it.
//   spd_gmr      GMR with an SPD(2) output: every mean symmetric positive definite, near the
//                profile the demonstrations were drawn about, its loop converged; drawn.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "scenes/figures/sphere_drawing.hpp"
#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;
using riemlab::test::vec;

TEST_CASE("s2_tracking: the LQR trajectories stay on S2, start at x0 and follow the tube", "[figures][beyond]") {
  const Rendered& r = rendered("s2_tracking");
  const json::Value& n = r.figure.numbers;
  const Eigen::Vector3d start = vec<3>(n["start"]);
  const json::Value& reference = n["reference"];
  REQUIRE(reference.size() >= 10);
  for (const char* which : {"with_transport", "without_transport"}) {
    INFO(which);
    const json::Value& t = n[which];
    const json::Value::Array& states = t["states"].as_array();
    REQUIRE(states.size() == reference.size());
    CHECK(t["max_off_unit_norm"].number() < 1e-12);
    CHECK((vec<3>(states.front()) - start).norm() == 0.0);
    CHECK(t["cost"].number() > 0.0);
  }
  const json::Value& with = n["with_transport"];
  CHECK(n["em"]["converged"].as_bool());
  CHECK(with["report"]["converged"].as_bool());
  // After the first quarter (the start lies off the tube), within 2 sigma of GMR's N(x | t).
  CHECK(with["max_mahalanobis_after_first_quarter"].number() < 2.0);
  // The end near the end of the reference (the last mean, tight at the demonstrations' end).
  const double last = with["distance_to_reference_mean"].as_array().back().number();
  CHECK(last < 0.05);
  // The two differ: without transport the precisions act in the wrong tangent basis.
  double apart = 0.0;
  const json::Value::Array& a = with["states"].as_array();
  const json::Value::Array& b = n["without_transport"]["states"].as_array();
  for (std::size_t i = 0; i < a.size(); ++i) apart = std::max(apart, (vec<3>(a[i]) - vec<3>(b[i])).norm());
  CHECK(apart > 1e-4);
  // Drawn where the numbers put them: the yellow curve and the start marker.
  int found = 0;
  for (std::size_t i = 0; i < a.size(); i += 10)
    found += nearest_colour_distance(r.image, project(r, 0, vec<3>(a[i])), palette::yellow, 2) < 70;
  CHECK(found >= static_cast<int>(7 * a.size() / 100));  // some lie under the tube's ellipses
  CHECK(nearest_colour_distance(r.image, project(r, 0, start), palette::black, 2) < 60);
  CHECK(drawn_share(r.image) > 0.2);
  CHECK(drawn_on_border(r.image, 2) == 0);
  // Beyond the paper, and said so.
  const FigureEntry* entry = find_figure("s2_tracking");
  REQUIRE(entry != nullptr);
  CHECK(entry->beyond_paper);
  CHECK(registry().back().beyond_paper);
}

TEST_CASE("spd_gmr: GMR's means are SPD matrices near the demonstrated profile", "[figures][beyond]") {
  const Rendered& r = rendered("spd_gmr");
  const json::Value& n = r.figure.numbers;
  CHECK(n["em"]["converged"].as_bool());
  const json::Value::Array& gmr = n["gmr"].as_array();
  REQUIRE(gmr.size() >= 5);
  for (const json::Value& g : gmr) {
    const Eigen::Matrix2d s = riemlab::test::to_matrix(g["mean"]);
    INFO(g["t"].number());
    CHECK(std::abs(s(0, 1) - s(1, 0)) <= 1e-12 * s.norm());
    CHECK(s.determinant() > 0.0);
    CHECK(s.trace() > 0.0);
    CHECK(g["report"]["converged"].as_bool());
    CHECK(g["distance_to_profile"].number() < 0.35);  // six noisy demonstrations about it
  }
  CHECK(n["max_distance_gmr_mean_to_profile"].number() < 0.35);
  // Drawn: red ellipses and the gray demonstrations, nothing cut at the edge.
  int red = 0;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const std::uint8_t* p = r.image.pixel(x, y);
      red += p[0] > 180 && p[1] < 90 && p[2] < 90;
    }
  CHECK(red > 500);
  CHECK(drawn_on_border(r.image, 2) == 0);
}

TEST_CASE("figures beyond the paper come after the paper's, and are not in the convergence table", "[figures][beyond]") {
  bool beyond = false;
  for (const FigureEntry& f : registry()) {
    INFO(f.name);
    if (beyond) CHECK(f.beyond_paper);  // none of the paper's after the first beyond it
    beyond = beyond || f.beyond_paper;
    CHECK(f.beyond_paper == (std::string(f.name).rfind("fig", 0) != 0));
  }
  CHECK(beyond);
}
