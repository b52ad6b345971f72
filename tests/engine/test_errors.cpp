// Bad input is refused with the right exception and a message naming the problem and the value:
// points off the manifold, covariances that are not symmetric positive definite, mismatched
// sizes, empty data, zero total weight, Log at the cut locus of S^2, Gauss-Newton that does not
// converge (ConvergenceError, or report.converged == false on request), non-finite input.
#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;
using R1xS2 = Product<R1, S2>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- Points off the manifold --------------------------------------------------------------

TEST_CASE("A point off S2 beyond kPointTolerance is refused, within it accepted",
          "[errors][domain]") {
  // Norm 1 + 2e-6: twice the tolerance.
  const S2::Point off(0.0, 0.0, 1.0 + 2 * kPointTolerance);
  CHECK_RAISES((Gaussian<S2>(off, Eigen::Matrix2d::Identity())), DomainError,
               Contains("Gaussian on S2: mean") && Contains("is not a point of S2") &&
                   Contains("its norm is 1.000002"));
  CHECK_RAISES(S2::log(S2::origin(), off), DomainError,
               Contains("argument x") && Contains("1.000002"));
  CHECK_RAISES(S2::exp(off, S2::Tangent::Zero()), DomainError, Contains("base point g"));

  // Norm 1 + 5e-7: within the tolerance, used after projection onto the sphere.
  const S2::Point near(0.0, 0.0, 1.0 + 0.5 * kPointTolerance);
  const Gaussian<S2> g(near, Eigen::Matrix2d::Identity());
  CHECK(g.mean().norm() == Approx(1.0).margin(1e-15));
}

TEST_CASE("A quaternion that is not unit is refused", "[errors][domain]") {
  const S3::Point off(1.1, 0.0, 0.0, 0.0);
  CHECK_RAISES((Gaussian<S3>(off, Eigen::Matrix3d::Identity())), DomainError,
               Contains("is not a unit quaternion") && Contains("its norm is 1.1"));
  CHECK_RAISES(S3::log(S3::origin(), off), DomainError, Contains("argument q"));
}

TEST_CASE("A product names the factor that is off its manifold", "[errors][domain]") {
  R1xS2::Point x;
  x << 0.5, 0.0, 0.0, 3.0;  // the S2 part has norm 3
  CHECK_RAISES((Gaussian<R1xS2>(x, Eigen::Matrix3d::Identity())), DomainError,
               Contains("(factor 1, S2, of R1 x S2)") && Contains("its norm is 3"));
}

TEST_CASE("Off-manifold data, initial estimates and conditioning inputs are refused",
          "[errors][domain]") {
  const std::vector<S2::Point> data = {S2::origin(), S2::Point(0.0, 2.0, 0.0)};
  CHECK_RAISES(mle<S2>(data), DomainError,
               Contains("mle: data point 1") && Contains("its norm is 2"));

  MleOptions<S2> bad_start;
  bad_start.initial = S2::Point(0.5, 0.0, 0.0);
  CHECK_RAISES(mle<S2>({S2::origin()}, {}, bad_start), DomainError,
               Contains("mle: initial estimate") && Contains("its norm is 0.5"));

  const std::vector<Gaussian<S2>> factors = {Gaussian<S2>(S2::origin(), Eigen::Matrix2d::Identity())};
  ProductOptions<S2> bad_product_start;
  bad_product_start.initial = S2::Point(0.0, 0.0, -1.5);
  CHECK_RAISES(product<S2>(factors, bad_product_start), DomainError,
               Contains("product: initial estimate") && Contains("its norm is 1.5"));

  using S2xR1 = Product<S2, R1>;
  S2xR1::Point mu;
  mu << 0.0, 0.0, 1.0, 0.0;
  const Gaussian<S2xR1> joint(mu, Eigen::Matrix3d::Identity());
  CHECK_RAISES(condition<0>(joint, S2::Point(0.0, 0.0, 2.0)), DomainError,
               Contains("condition: input x_I") && Contains("its norm is 2"));
}

// ---- Covariances --------------------------------------------------------------------------

TEST_CASE("A covariance that is not symmetric positive definite is refused", "[errors][covariance]") {
  Eigen::Matrix2d asymmetric;
  asymmetric << 1.0, 0.5, 0.0, 1.0;
  CHECK_RAISES((Gaussian<S2>(S2::origin(), asymmetric)), CovarianceError,
               Contains("is not symmetric") && Contains("largest |S - S^T| entry 0.5"));

  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
  CHECK_RAISES((Gaussian<S2>(S2::origin(), indefinite)), CovarianceError,
               Contains("is not positive definite") && Contains("smallest eigenvalue -1"));

  CHECK_RAISES((Gaussian<R3>(R3::Point::Zero(), Eigen::Matrix3d::Zero())), CovarianceError,
               Contains("is not positive definite") && Contains("smallest eigenvalue 0"));
  // The bimanual poses' 12 x 12 covariance, worded at dynamic size (covariance_error.cpp).
  using Poses = Product<R3, S3, R3, S3>;
  Poses::Matrix flipped = Poses::Matrix::Identity();
  flipped(11, 11) = -0.25;
  CHECK_RAISES((Gaussian<Poses>(Poses::origin(), flipped)), CovarianceError,
               Contains("Gaussian on R3 x S3 x R3 x S3: covariance [[1, 0") &&
                   Contains("is not positive definite (smallest eigenvalue -0.25)"));

  // Symmetric within kSymmetryTolerance: accepted and symmetrised.
  Eigen::Matrix2d nearly = Eigen::Matrix2d::Identity();
  nearly(0, 1) = 0.1 * kSymmetryTolerance;
  const Gaussian<S2> g(S2::origin(), nearly);
  CHECK(g.covariance()(0, 1) == g.covariance()(1, 0));
}

TEST_CASE("MLE of degenerate data without regularization reports a singular covariance",
          "[errors][covariance]") {
  const std::vector<S2::Point> same(5, S2::Point(0.6, 0.0, 0.8));
  CHECK_RAISES(mle<S2>(same), CovarianceError,
               Contains("mle: the estimated covariance is singular") && Contains("regularization"));
  // A regularization that adds a floor makes it a valid (tiny, isotropic) estimate.
  MleOptions<S2> floor;
  floor.regularization = Regularization::min_eigenvalue(1e-6);
  CHECK_THAT(test::dense(mle<S2>(same, {}, floor).gaussian.covariance()),
             test::IsNear(1e-6 * Eigen::Matrix2d::Identity(), 1e-15));
}

// ---- Sizes, empty data, weights -----------------------------------------------------------

TEST_CASE("Mismatched sizes, empty data and bad weights are refused", "[errors][data]") {
  const std::vector<S2::Point> data = {S2::origin(), S2::Point(1.0, 0.0, 0.0),
                                       S2::Point(0.0, 1.0, 0.0), S2::Point(0.6, 0.0, 0.8)};
  CHECK_RAISES(mle<S2>(data, {0.2, 0.3, 0.5}), DimensionError, Contains("mle: 3 weights for 4 points"));
  CHECK_RAISES(mle<S2>(std::vector<S2::Point>{}), DataError, Contains("mle: no data points"));
  CHECK_RAISES(mle<S2>(data, {0.0, 0.0, 0.0, 0.0}), DataError, Contains("the weights sum to zero"));
  CHECK_RAISES(mle<S2>(data, {0.5, -0.5, 0.5, 0.5}), DataError,
               Contains("weight 1 is -0.5") && Contains("must be finite and >= 0"));
  CHECK_RAISES(product<S2>(std::vector<Gaussian<S2>>{}), DataError,
               Contains("product: no Gaussians to multiply"));
  // Zero weights on some points are fine: those points are ignored.
  const Estimate<S2> e = mle<S2>(data, {0.0, 1.0, 1.0, 0.0});
  CHECK(S2::distance(e.gaussian.mean(), S2::Point(1.0, 1.0, 0.0).normalized()) < 1e-9);
}

// ---- The cut locus ------------------------------------------------------------------------

TEST_CASE("Log at the antipode of S2 raises DomainError naming the cut locus", "[errors][domain]") {
  CHECK_RAISES(S2::log(S2::origin(), S2::Point(0.0, 0.0, -1.0)), DomainError,
               Contains("is the antipode of the base point (the cut locus)") &&
                   Contains("(0, 0, -1)"));
  const S2::Point g = S2::Point(0.3, -0.4, 0.5).normalized();
  // The message names the caller's x and g, not the rotated point.
  CHECK_RAISES(S2::log(g, S2::Point(-g)), DomainError,
               Contains("x = " + format(S2::Point(-g))) && Contains("g = " + format(g)));
  CHECK_RAISES(S2::transport(g, S2::Point(-g)), DomainError, Contains("antipode"));
  // Through the Gaussian: the density at the antipode of the mean is not defined.
  const Gaussian<S2> gaussian(g, Eigen::Matrix2d::Identity());
  CHECK_RAISES(gaussian.log_density(S2::Point(-g)), DomainError, Contains("antipode"));
}

TEST_CASE("Exp of a non-finite tangent vector raises DomainError naming it", "[errors][domain]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_RAISES(S2::exp(S2::origin(), S2::Tangent(nan, 0.0)), DomainError,
               Contains("S2 Exp_g: tangent vector") && Contains("not finite"));
  CHECK_RAISES(S3::exp(S3::origin(), S3::Tangent(0.0, inf, 0.0)), DomainError,
               Contains("S3 Exp_g: tangent vector") && Contains("not finite"));
  CHECK_RAISES(R3::exp(R3::origin(), R3::Tangent(0.0, 0.0, nan)), DomainError, Contains("not finite"));
  using P = Product<R1, S2>;
  CHECK_RAISES(P::exp(P::origin(), P::Tangent(0.0, nan, 0.0)), DomainError, Contains("S2 Exp_g"));
}

// ---- Gauss-Newton that does not converge --------------------------------------------------

TEST_CASE("Gauss-Newton capped before convergence: ConvergenceError, or a report that says so",
          "[errors][convergence]") {
  GaussNewtonOptions one_step;
  one_step.max_iterations = 1;
  GaussNewtonOptions one_step_quiet = one_step;
  one_step_quiet.throw_if_not_converged = false;
  auto check_report = [&](const ConvergenceReport& report) {
    CHECK_FALSE(report.converged);
    CHECK(report.iterations == 1);
    CHECK(report.steps.size() == 1);
    CHECK(report.final_step >= one_step.tolerance);
  };

  SECTION("mle") {
    const std::vector<S2::Point> data = {S2::origin(), S2::Point(1.0, 0.0, 0.0),
                                         S2::Point(0.0, 1.0, 0.0)};
    MleOptions<S2> options;
    options.gauss_newton = one_step;
    CHECK_RAISES(mle<S2>(data, {}, options), ConvergenceError,
                 Contains("mle: Gauss-Newton did not converge") &&
                     Contains("NOT converged in 1 iterations") && Contains("tolerance 1e-10"));
    options.gauss_newton = one_step_quiet;
    check_report(mle<S2>(data, {}, options).report);
  }
  SECTION("product") {
    const std::vector<Gaussian<S2>> factors = {
        Gaussian<S2>(S2::origin(), 0.1 * Eigen::Matrix2d::Identity()),
        Gaussian<S2>(S2::Point(1.0, 0.0, 0.0), 0.2 * Eigen::Matrix2d::Identity())};
    ProductOptions<S2> options;
    options.gauss_newton = one_step;
    CHECK_RAISES(product<S2>(factors, options), ConvergenceError,
                 Contains("product: Gauss-Newton did not converge") && Contains("1 iterations"));
    options.gauss_newton = one_step_quiet;
    check_report(product<S2>(factors, options).report);
  }
  SECTION("conditioning") {
    R1xS2::Point mu;
    mu << 0.0, 0.0, 0.0, 1.0;
    R1xS2::Matrix sigma = R1xS2::Matrix::Identity();
    sigma(0, 1) = sigma(1, 0) = 0.5;
    const Gaussian<R1xS2> joint(mu, sigma);
    ConditionOptions options;
    options.gauss_newton = one_step;  // with transport it needs 2 steps: one to move, one to stop
    CHECK_RAISES(condition<0>(joint, R1::Point(1.0), options), ConvergenceError,
                 Contains("condition: Gauss-Newton did not converge") && Contains("1 iterations"));
    options.gauss_newton = one_step_quiet;
    check_report(condition<0>(joint, R1::Point(1.0), options).report);
  }
}

TEST_CASE("Gauss-Newton options that cannot work are refused", "[errors][convergence]") {
  MleOptions<R3> options;
  options.gauss_newton.tolerance = 0.0;
  CHECK_RAISES(mle<R3>({R3::Point::Zero()}, {}, options), Error,
               Contains("mle: Gauss-Newton needs tolerance > 0"));
  options.gauss_newton.tolerance = 1e-10;
  options.gauss_newton.max_iterations = 0;
  CHECK_RAISES(mle<R3>({R3::Point::Zero()}, {}, options), Error, Contains("max_iterations >= 1"));
}

// ---- Non-finite input ---------------------------------------------------------------------

TEST_CASE("Non-finite input is refused, never turned into a silent NaN", "[errors][nonfinite]") {
  CHECK_RAISES(S2::log(S2::origin(), S2::Point(kNaN, 0.0, 1.0)), DomainError,
               Contains("is not a point of S2") && Contains("nan"));
  CHECK_RAISES(S3::log(S3::origin(), S3::Point(1.0, kInf, 0.0, 0.0)), DomainError,
               Contains("is not a unit quaternion") && Contains("inf"));
  CHECK_RAISES(R3::log(R3::Point::Zero(), R3::Point(0.0, kInf, 0.0)), DomainError,
               Contains("of R3 is not finite") && Contains("inf"));
  CHECK_RAISES((Gaussian<R3>(R3::Point(kNaN, 0.0, 0.0), Eigen::Matrix3d::Identity())), DomainError,
               Contains("Gaussian on R3: mean") && Contains("not finite"));

  Eigen::Matrix2d sigma = Eigen::Matrix2d::Identity();
  sigma(1, 1) = kInf;
  CHECK_RAISES((Gaussian<S2>(S2::origin(), sigma)), CovarianceError,
               Contains("has non-finite entries") && Contains("inf"));

  const std::vector<S2::Point> data = {S2::origin(), S2::Point(1.0, 0.0, 0.0)};
  CHECK_RAISES(mle<S2>(data, {kNaN, 1.0}), DataError, Contains("weight 0 is nan"));
  CHECK_RAISES(mle<S2>(data, {kInf, 1.0}), DataError, Contains("weight 0 is inf"));

  R1xS2::Point mu;
  mu << 0.0, 0.0, 0.0, 1.0;
  const Gaussian<R1xS2> joint(mu, Eigen::Matrix3d::Identity());
  CHECK_RAISES(condition<0>(joint, R1::Point(kNaN)), DomainError,
               Contains("condition: input x_I") && Contains("not finite"));
}

}  // namespace
}  // namespace riemlab
