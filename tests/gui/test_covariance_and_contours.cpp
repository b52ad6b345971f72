// Covariance ellipses as the panel edits them, contour lines, and the teaching mode's steps.
#include <catch2/catch.hpp>

#include <cmath>

#include "app/gui/contours.hpp"
#include "app/gui/covariance_2d.hpp"
#include "app/gui/teaching.hpp"
#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

using namespace riemlab;
using namespace riemlab::gui;

TEST_CASE("ellipse parameters and covariances round trip", "[gui][covariance]") {
  for (const EllipseParameters e : {EllipseParameters{0.3, 0.1, 25.0}, EllipseParameters{0.2, 0.05, -70.0},
                                    EllipseParameters{0.5, 0.49, 89.0}}) {
    const Eigen::Matrix2d c = covariance_of(e);
    CHECK((c - c.transpose()).norm() == 0.0);
    const EllipseParameters back = ellipse_of(c);
    CHECK(back.sigma1 == Approx(e.sigma1));
    CHECK(back.sigma2 == Approx(e.sigma2));
    CHECK(back.angle_deg == Approx(e.angle_deg));
    CHECK((covariance_of(back) - c).norm() < 1e-12);
  }
  const Eigen::Matrix2d round = covariance_of({0.2, 0.2, 40.0});
  CHECK((round - 0.04 * Eigen::Matrix2d::Identity()).norm() < 1e-15);
}

TEST_CASE("a zero standard deviation is clamped, never a singular covariance", "[gui][covariance]") {
  const EllipseParameters flat{0.3, 0.0, 10.0};
  CHECK(needs_clamping(flat));
  CHECK_FALSE(needs_clamping({0.3, 0.01, 10.0}));
  CHECK(needs_clamping({std::nan(""), 0.1, 0.0}));
  const Eigen::Matrix2d c = covariance_of(flat);
  const Eigen::Vector2d eig = symmetric_eigen<2>(c).values;
  CHECK(eig.minCoeff() == Approx(kMinStdDev * kMinStdDev));
  CHECK(eig.maxCoeff() == Approx(0.09));
}

TEST_CASE("contours of z on the sphere are circles of latitude", "[gui][contours]") {
  const auto z = [](const Eigen::Vector3f& x) { return x.z(); };
  const std::vector<float> levels = evenly_spaced_levels(-1.0f, 1.0f, 3);  // -0.5, 0, 0.5
  REQUIRE(levels.size() == 3);
  CHECK(levels[1] == Approx(0.0f).margin(1e-7));
  const auto lines = sphere_contours(z, levels, 60);
  REQUIRE(lines.size() == 3);  // one closed loop per level
  for (const auto& line : lines) {
    CHECK(line.size() > 100);
    const float level = line.front().z();
    for (const Eigen::Vector3f& p : line) {
      CHECK(p.norm() == Approx(1.0f));
      CHECK(p.z() == Approx(level).margin(2e-3));
    }
    CHECK((line.front() - line.back()).norm() < 1e-6f);  // closed
  }
}

TEST_CASE("teaching steps retrace the product's Gauss-Newton and reach its estimate", "[gui][teaching]") {
  const std::vector<Gaussian<S2>> gs = {
      Gaussian<S2>(Eigen::Vector3d(-0.43, 0.1, 0.9).normalized(), Eigen::Matrix2d{{0.12, 0.04}, {0.04, 0.06}}),
      Gaussian<S2>(Eigen::Vector3d(0.42, -0.15, 0.9).normalized(), Eigen::Matrix2d{{0.05, -0.02}, {-0.02, 0.14}})};
  TeachingStepper stepper("product", gs[0].mean(), [&](const Eigen::Vector3d& at) {
    ProductOptions<S2> one;
    one.gauss_newton.max_iterations = 1;
    one.gauss_newton.throw_if_not_converged = false;
    one.initial = at;
    return Eigen::Vector3d(product<S2>(gs, one).gaussian.mean());
  });
  for (int i = 0; i < 8 && !stepper.converged(); ++i) {
    const TeachingStep& s = stepper.step();
    // Delta is the step on the tangent plane: Exp_from(Delta) is the new estimate.
    CHECK((S2::exp(s.from, s.delta) - s.to).norm() < 1e-12);
  }
  const Estimate<S2> full = product<S2>(gs);
  CHECK(stepper.converged());
  CHECK(static_cast<int>(stepper.steps().size()) == full.report.iterations);
  for (std::size_t i = 0; i < stepper.steps().size(); ++i) {
    CHECK(stepper.steps()[i].norm == Approx(full.report.steps[i]).margin(1e-12));
  }
  CHECK((stepper.estimate() - full.gaussian.mean()).norm() < 1e-12);

  render::Scene scene;
  draw_teaching_steps(stepper, scene);
  CHECK(scene.tangent_planes.size() == 1);  // at the last step's estimate
  CHECK(scene.markers.size() == stepper.steps().size() + 1);
  stepper.restart();
  CHECK(stepper.steps().empty());
  CHECK((stepper.estimate() - gs[0].mean()).norm() < 1e-15);
}
