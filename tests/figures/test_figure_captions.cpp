// For each figure, checks of what its caption claims, made on the drawn picture and on the
// numbers written beside it (the JSON), plus: nothing blank, nothing cut by the picture's edge.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scenes/figures/sphere_drawing.hpp"
#include "engine/linalg/symmetric_eigen.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/typed/product.hpp"
#include "engine/typed/task_parameters.hpp"
#include "engine/manifold/sphere2.hpp"
#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;
using riemlab::test::to_matrix;
using riemlab::test::vec;

namespace {

const std::vector<std::string> kCoreFigures = {"fig1a", "fig1b", "fig2a", "fig2b", "fig3a", "fig3b",
                                               "fig4a", "fig4b", "fig5a", "fig5b", "fig5c", "fig9"};

Eigen::Vector3d point(const json::Value& v) { return vec<3>(v); }

// The pixel of the largest finite value of a field image, and that value.
std::pair<Eigen::Vector2i, float> hottest(const render::FloatImage& f) {
  Eigen::Vector2i at(-1, -1);
  float best = -std::numeric_limits<float>::infinity();
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x)
      if (std::isfinite(f.at(x, y)) && f.at(x, y) > best) {
        best = f.at(x, y);
        at = {x, y};
      }
  return {at, best};
}

}  // namespace

TEST_CASE("every figure is drawn: not blank, not clipped, numbers present", "[figures]") {
  for (const std::string& name : kCoreFigures) {
    INFO(name);
    const Rendered& r = rendered(name);
    CHECK(r.figure.name == name);
    CHECK(r.figure.numbers["figure"].string() == name);
    CHECK(!r.figure.numbers["caption"].string().empty());
    // Not blank: the sphere and its drawings cover a good part of the picture in many colours
    // (shading alone gives hundreds).
    CHECK(drawn_share(r.image) > 0.2);
    CHECK(distinct_colours(r.image) > 200);
    // Not clipped: nothing touches the outermost two rows and columns.
    CHECK(drawn_on_border(r.image, 2) == 0);
  }
}

TEST_CASE("fig1a: Log_g(p) in T_g has the length of the geodesic from g to p", "[figures]") {
  const Rendered& r = rendered("fig1a");
  const json::Value& n = r.figure.numbers;
  const Eigen::Vector3d g = point(n["g"]);
  REQUIRE(n["points"].size() >= 2);
  for (const json::Value& p : n["points"].as_array()) {
    CHECK(p["norm_log_g_p"].number() == Approx(p["geodesic_distance"].number()).margin(1e-12));
    CHECK(p["round_trip_error"].number() < 1e-12);
    // The image of p lies in the tangent plane at g: (q - g) . g = 0.
    CHECK(std::abs((point(p["log_g_p_world"]) - g).dot(g)) < 1e-12);
    // Drawn where the numbers say: p as a red marker, Log_g(p) as a blue one.
    CHECK(nearest_colour_distance(r.image, project(r, 0, point(p["p"])), palette::red, 1) < 40);
    CHECK(nearest_colour_distance(r.image, project(r, 0, point(p["log_g_p_world"])), palette::blue, 1) < 40);
  }
}

TEST_CASE("fig1b: the action keeps the distance to the base point", "[figures]") {
  const Rendered& r = rendered("fig1b");
  const json::Value& n = r.figure.numbers;
  CHECK(n["distance_g_p_g"].number() == Approx(n["distance_h_p_h"].number()).margin(1e-12));
  CHECK((vec<2>(n["log_g_p_g"]) - vec<2>(n["log_h_p_h"])).norm() < 1e-12);
  // p_g and p_h are different points (the action moved it).
  CHECK(S2::distance(point(n["p_g"]), point(n["p_h"])) > 0.3);
  CHECK(nearest_colour_distance(r.image, project(r, 0, point(n["p_h"])), palette::blue, 1) < 40);
}

TEST_CASE("fig2a: transport from e to g is the identity in the bases R_e^g B2", "[figures]") {
  const Rendered& r = rendered("fig2a");
  for (const json::Value& p : r.figure.numbers["points"].as_array()) {
    const Eigen::Vector3d g = point(p["g"]);
    const Eigen::MatrixXd basis = to_matrix(p["basis"]);
    CHECK((to_matrix(p["transport_from_e"]) - Eigen::Matrix2d::Identity()).norm() < 1e-12);
    CHECK((basis.transpose() * basis - Eigen::Matrix2d::Identity()).norm() < 1e-12);
    CHECK((basis.transpose() * g).norm() < 1e-12);  // tangent at g
  }
}

TEST_CASE("fig2b: the bases of T_g and T_h are misaligned and transport compensates", "[figures]") {
  const Rendered& r = rendered("fig2b");
  const json::Value& n = r.figure.numbers;
  // g and h are not on one geodesic through e: the misalignment is visible (> 5 degrees).
  CHECK(std::abs(n["misalignment_angle"].number()) > 5.0 * M_PI / 180.0);
  // Transport keeps the vector's length and its angle to the geodesic g -> h.
  CHECK(vec<2>(n["transported_p"]).norm() == Approx(vec<2>(n["p"]).norm()).epsilon(1e-12));
  CHECK(n["angle_p_to_geodesic_at_g"].number() ==
        Approx(n["angle_transported_p_to_geodesic_at_h"].number()).margin(1e-9));
  // The transported vector is drawn (orange) at its tip.
  const Eigen::Vector3d h = point(n["h"]);
  const Eigen::Vector3d tip = h + to_matrix(n["basis_at_h"]) * vec<2>(n["transported_p"]);
  CHECK(nearest_colour_distance(r.image, project(r, 0, tip), palette::orange, 2) < 40);
}

TEST_CASE("fig3a: the hottest pixel of the true heatmap is at the product's mode", "[figures]") {
  const Rendered& r = rendered("fig3a");
  const json::Value& n = r.figure.numbers;
  REQUIRE(n["product"]["report"]["converged"].as_bool());
  CHECK(n["product"]["stationary_point"].string() == "mode");
  const Eigen::Vector3d mode = point(n["product"]["mean"]);
  // The largest log-likelihood sampled over the sphere is at the product's mean (within the
  // sampling's spacing, ~0.025 rad for 20,000 points).
  CHECK(S2::distance(point(n["true_log_likelihood"]["sphere_argmax"]), mode) < 0.03);
  for (int panel : {0, 1}) {
    INFO("panel " << panel);
    const render::FloatImage field = renderer().field_values(r.figure, panel, r.width(), r.height());
    const auto [pixel, value] = hottest(field);
    const Eigen::Vector2d expected = project(r, panel, mode) - Eigen::Vector2d(panel * kPanelSize, 0);
    // Pixel centres vs. the projected point: within 2 pixels at 256 pixels per panel.
    CHECK((pixel.cast<double>() + Eigen::Vector2d(0.5, 0.5) - expected).norm() < 2.5);
    // The value there is the true log-likelihood at the mode (float precision of the shader).
    CHECK(value == Approx(n["product"]["log_likelihood_at_mean"].number()).margin(2e-3));
    // And it is drawn red (the top of the paper's map is dark red: red dominates).
    const Eigen::Vector3i rgb = rgb_at(r.image, static_cast<int>(expected.x()) + panel * kPanelSize + 3,
                                       static_cast<int>(expected.y()) + 3);
    CHECK(rgb.x() > rgb.y() + 60);
    CHECK(rgb.x() > rgb.z() + 60);
  }
}

TEST_CASE("fig3b: two modes and a saddle, and Gauss-Newton ends at the saddle", "[figures]") {
  const Rendered& r = rendered("fig3b");
  const json::Value& n = r.figure.numbers;
  // The modes of eq. (12), found by gradient ascent, and where the product's Gauss-Newton ends.
  std::vector<Eigen::Vector3d> modes, saddles;
  double mode_value = -1e300;
  for (const json::Value& m : n["true_stationary_points"]["modes"].as_array()) {
    modes.push_back(point(m["point"]));
    mode_value = std::max(mode_value, m["log_likelihood"].number());
    CHECK(vec<2>(m["hessian_eigenvalues"]).maxCoeff() < 0.0);
  }
  REQUIRE(modes.size() == 2);
  CHECK(S2::distance(modes[0], modes[1]) > 0.5);
  double saddle_value = 0;
  for (const json::Value& s : n["gauss_newton_starts"].as_array()) {
    CHECK(s["report"]["converged"].as_bool());
    // Sec. III-A: "a saddle point to which the gradient descent could converge": here from every start.
    CHECK(s["kind"].string() == "saddle");
    saddles.push_back(point(s["converged_to"]));
    saddle_value = s["log_likelihood"].number();
  }
  REQUIRE(!saddles.empty());
  CHECK(saddle_value < mode_value - 0.3);
  // The true heatmap has a local maximum at each mode: the field there beats its surroundings
  // 6 pixels away and the saddle.
  const render::FloatImage field = renderer().field_values(r.figure, 0, r.width(), r.height());
  auto value_at = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector2d p = project(r, 0, x);
    return field.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  for (const Eigen::Vector3d& m : modes) {
    const Eigen::Vector2d p = project(r, 0, m);
    const float centre = value_at(m);
    for (const auto& d : {Eigen::Vector2i(6, 0), Eigen::Vector2i(-6, 0), Eigen::Vector2i(0, 6),
                          Eigen::Vector2i(0, -6)}) {
      const float around = field.at(static_cast<int>(p.x()) + d.x(), static_cast<int>(p.y()) + d.y());
      if (std::isfinite(around)) CHECK(centre > around);
    }
    CHECK(centre > value_at(saddles.front()));
  }
}

TEST_CASE("fig4: task parameters keep the Gaussian's shape and its place relative to the frame",
          "[figures]") {
  const json::Value& a = rendered("fig4a").figure.numbers;
  const json::Value& b = rendered("fig4b").figure.numbers;
  const Eigen::Vector3d mu = point(a["local_gaussian"]["mean"]);
  const double d = S2::distance(S2::origin(), mu);
  // A is a rotation of T_e: the rotated mean keeps its distance to e, and moving to b keeps it
  // as the distance to b (eq. 26).
  CHECK(a["rotated_gaussian"]["mean"].numbers(3) != a["local_gaussian"]["mean"].numbers(3));
  CHECK(S2::distance(S2::origin(), point(a["rotated_gaussian"]["mean"])) == Approx(d).epsilon(1e-12));
  CHECK(b["distance_b_to_moved_mean"].number() == Approx(d).epsilon(1e-12));
  // Rotation and transport keep the covariance's eigenvalues (eq. 27).
  auto eig = [](const json::Value& c) {
    return symmetric_eigen<2>(Eigen::Matrix2d(to_matrix(c))).values;
  };
  const Eigen::Vector2d e0 = eig(a["local_gaussian"]["covariance"]);
  CHECK((eig(b["moved_gaussian"]["covariance"]) - e0).norm() < 1e-12);
  CHECK((eig(a["rotated_gaussian"]["covariance"]) - e0).norm() < 1e-12);
}

TEST_CASE("fig9: transported conditioned means lie on a geodesic, the others do not", "[figures]") {
  const Rendered& r = rendered("fig9");
  const json::Value& with = r.figure.numbers["with_transport"];
  const json::Value& without = r.figure.numbers["without_transport"];
  CHECK(with["converged_count"].integer() == with["count"].integer());
  CHECK(with["max_distance_to_geodesic_through_outer_means"].number() < 1e-9);
  CHECK(with["max_distance_to_closed_form"].number() < 1e-9);
  // Without transport the means leave the geodesic through their outer points by far more than
  // the drawing's resolution (0.02 rad is ~1.3 pixels at this size, ~5 at 1024).
  CHECK(without["max_distance_to_geodesic_through_outer_means"].number() > 0.02);
  // Every mean is drawn in its colour where the numbers put it.
  for (const json::Value& m : with["means"].as_array())
    CHECK(nearest_colour_distance(r.image, project(r, 0, point(m["mean"])), palette::yellow, 1) < 60);
  int blue_found = 0, blue_total = 0;
  for (const json::Value& m : without["means"].as_array()) {
    if (!m.contains("mean")) continue;
    ++blue_total;
    blue_found += nearest_colour_distance(r.image, project(r, 0, point(m["mean"])), palette::blue, 1) < 60;
  }
  // Blue markers may be hidden under yellow ones where the two series cross (at t = mu_t).
  CHECK(blue_found >= blue_total - 2);
}

// Fig. 5: the TP-GMM toy example on R x S^2 (Sec. IV).
namespace {

using Toy = Product<R1, S2>;

Gaussian<Toy> toy_gaussian(const json::Value& g) {
  return Gaussian<Toy>(vec<4>(g["mean"]), Eigen::Matrix3d(to_matrix(g["covariance"])));
}

}  // namespace

TEST_CASE("fig5a: each frame's K = 3 GMM is learnt by EM from data seen from that frame", "[figures]") {
  const Rendered& r = rendered("fig5a");
  const json::Value& n = r.figure.numbers;
  REQUIRE(n["local_models"].size() == 2);
  for (int j : {0, 1}) {
    INFO("frame " << j);
    const json::Value& model = n["local_models"].at(j);
    CHECK(model["components"].size() == 3);
    CHECK(model["em"]["converged"].as_bool());
    double prior_sum = 0.0;
    for (const json::Value& p : model["priors"].as_array()) prior_sum += p.number();
    CHECK(prior_sum == Approx(1.0).margin(1e-12));
    // Each component's spatial mean is drawn in its frame's colour (start red, end blue).
    const Eigen::Vector4f colour = j == 0 ? palette::red : palette::blue;
    for (const json::Value& c : model["components"].as_array()) {
      const Eigen::Vector3d mu = vec<4>(c["mean"]).tail<3>();
      CHECK(nearest_colour_distance(r.image, project(r, j, mu), colour, 2) < 60);
    }
  }
}

TEST_CASE("fig5b: each GMM moves with its frame by eqs. 26-27", "[figures]") {
  const json::Value& a = rendered("fig5a").figure.numbers;
  const json::Value& b = rendered("fig5b").figure.numbers;
  REQUIRE(b["new_frames"].size() == 2);
  for (int j : {0, 1}) {
    INFO("frame " << j);
    const TaskParameters<Toy> frame(Eigen::Matrix3d(to_matrix(b["new_frames"].at(j)["A"])),
                                    vec<4>(b["new_frames"].at(j)["b"]));
    for (int k = 0; k < 3; ++k) {
      const Gaussian<Toy> local = toy_gaussian(a["local_models"].at(j)["components"].at(k));
      const Gaussian<Toy> global = toy_gaussian(b["global_models"].at(j)["components"].at(k));
      const Gaussian<Toy> moved = frame.to_global(local);
      CHECK((moved.mean() - global.mean()).norm() < 1e-9);
      CHECK((moved.covariance() - global.covariance()).norm() < 1e-9);
      // The component keeps its distance to the frame's origin on S^2 (A is a rotation there).
      CHECK(S2::distance(S2::origin(), local.mean().tail<3>()) ==
            Approx(S2::distance(frame.b().tail<3>(), global.mean().tail<3>())).margin(1e-9));
    }
  }
}

TEST_CASE("fig5c: the reproduction runs from the new start to the new end, drawn in yellow", "[figures]") {
  const Rendered& r = rendered("fig5c");
  const json::Value& n = r.figure.numbers;
  CHECK(n["product_converged_count"].integer() == n["step_count"].integer());
  CHECK(n["step_count"].integer() >= 50);
  // As in the toy example's engine test: within 0.05 rad of the moved frames' origins.
  CHECK(n["distance_first_mean_to_new_start"].number() < 0.05);
  CHECK(n["distance_last_mean_to_new_end"].number() < 0.05);
  CHECK(S2::distance(point(n["new_start"]), point(n["new_end"])) > 0.5);
  // Every step's Gaussian is the product (eqs. 12-15) of the two frames' GMR Gaussians written
  // beside it, and is tighter than either.
  const json::Value& steps = n["steps"];
  for (std::size_t k = 0; k < steps.size(); k += 10) {
    INFO("step " << k);
    const auto s2_gaussian = [](const json::Value& g) {
      return Gaussian<S2>(point(g["mean"]), Eigen::Matrix2d(to_matrix(g["covariance"])));
    };
    const std::vector<Gaussian<S2>> frames{s2_gaussian(steps.at(k)["frames"].at(0)),
                                           s2_gaussian(steps.at(k)["frames"].at(1))};
    const Estimate<S2> expected = riemlab::product<S2>(frames);
    const Eigen::Vector3d p = point(steps.at(k)["product"]["mean"]);
    CHECK(S2::distance(p, expected.gaussian.mean()) < 1e-8);
    const double det = Eigen::Matrix2d(to_matrix(steps.at(k)["product"]["covariance"])).determinant();
    CHECK(det < frames[0].covariance().determinant());
    CHECK(det < frames[1].covariance().determinant());
    // The yellow reproduction passes through the product's mean in the picture.
    CHECK(nearest_colour_distance(r.image, project(r, 0, p), palette::yellow, 2) < 60);
  }
}
