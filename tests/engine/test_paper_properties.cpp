// Properties the paper states or relies on:
//   - Fig. 9 (Sec. III-C): conditioning on a Euclidean input with parallel transport puts the
//     conditioned means on one geodesic; without transport they leave it;
//   - the product (eqs. 12-15) of P identical Gaussians keeps the mean and divides the covariance
//     by P.
// On R^d every operation reduces to its closed Euclidean form: test_euclidean_forms.cpp and
// test_euclidean_conditioning.cpp (apart, so that no one file instantiates the engine for every
// product manifold: each such file costs the compiler about a minute and a gigabyte).
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab {
namespace {

using test::dense;
using test::IsNear;

using R1xS2 = Product<R1, S2>;

// ---- Fig. 9: conditioning N(x | t), x on S^2, t in R --------------------------------------

// A strongly correlated joint Gaussian on R1 x S2: t ~ N(0, 1), the S^2 part correlated with t at
// 0.94 / 0.82 along both tangent axes. Its mean mu_O sits at 40 degrees from the north pole and
// its regression direction Sigma_OI is oblique to the meridian through mu_O: that is where the
// tangent bases R_e^x B2 twist against the parallel-transported frame along the geodesic (along
// a meridian through e they would not, and with or without transport would agree).
Gaussian<R1xS2> fig9_joint() {
  R1xS2::Point mu;
  const double colatitude = 40.0 * std::numbers::pi / 180.0;
  mu << 0.0, std::sin(colatitude) * std::cos(0.7), std::sin(colatitude) * std::sin(0.7),
      std::cos(colatitude);
  const Eigen::Vector2d sigma_oi(0.2, 0.1);  // regression slope per unit of t (Var t = 1)
  R1xS2::Matrix sigma;
  sigma(0, 0) = 1.0;
  sigma.block<2, 1>(1, 0) = sigma_oi;
  sigma.block<1, 2>(0, 1) = sigma_oi.transpose();
  sigma.block<2, 2>(1, 1) = sigma_oi * sigma_oi.transpose() + 0.005 * Eigen::Matrix2d::Identity();
  return Gaussian<R1xS2>(mu, sigma);
}

// The conditioned means for t = -3 ... 3 (displacements up to 0.67 rad along the sphere).
std::vector<S2::Point> fig9_means(bool parallel_transport, bool& all_converged) {
  ConditionOptions options;
  options.parallel_transport = parallel_transport;
  options.gauss_newton.throw_if_not_converged = false;
  const Conditioner<R1xS2, 0> conditioner(fig9_joint(), options);
  std::vector<S2::Point> means;
  all_converged = true;
  for (double t = -3.0; t <= 3.0 + 1e-9; t += 0.5) {
    const Estimate<S2> e = conditioner(R1::Point(t));
    all_converged = all_converged && e.report.converged;
    means.push_back(e.gaussian.mean());
  }
  return means;
}

// Largest |dot(n, x)| over the means, n the normal of the great circle through the outer two.
double distance_from_great_circle(const std::vector<S2::Point>& means) {
  const S2::Point normal = means.front().cross(means.back()).normalized();
  double worst = 0.0;
  for (const S2::Point& x : means) worst = std::max(worst, std::abs(normal.dot(x)));
  return worst;
}

TEST_CASE("Fig. 9: with transport, the conditioned means lie on one geodesic",
          "[paper][fig9][conditioning]") {
  bool converged = false;
  const std::vector<S2::Point> means = fig9_means(true, converged);
  CHECK(converged);
  CHECK(distance_from_great_circle(means) < 1e-10);

  // docs/conventions.md: with a Euclidean input the loop reaches the closed form
  // Exp_muO(Sigma_OI Sigma_II^-1 (t - mu_t)) in one step (a second one confirms |Delta| ~ 0).
  const Gaussian<R1xS2> joint = fig9_joint();
  const S2::Point mu_o = joint.mean().tail<3>();
  const Eigen::Vector2d slope = joint.covariance().block<2, 1>(1, 0) / joint.covariance()(0, 0);
  for (const double t : {-3.0, -0.5, 2.0}) {
    INFO("t = " << t);
    const Estimate<S2> e = condition<0>(joint, R1::Point(t));
    CHECK(e.report.iterations <= 2);
    CHECK_THAT(dense(e.gaussian.mean()), IsNear(S2::exp(mu_o, slope * t), 1e-10));
  }
}

TEST_CASE("Fig. 9: without transport, the conditioned means leave the geodesic",
          "[paper][fig9][conditioning]") {
  bool converged = false;
  const std::vector<S2::Point> means = fig9_means(false, converged);
  CHECK(converged);  // converged, so the deviation is the fixed point's, not an unfinished loop
  const double deviation = distance_from_great_circle(means);
  INFO("largest distance from the great circle: " << deviation);
  CHECK(deviation > 1e-3);
}

// ---- Product of identical Gaussians -------------------------------------------------------

TEMPLATE_TEST_CASE("The product of P identical Gaussians keeps the mean, divides Sigma by P",
                   "[paper][product]", S2, S3, R1xS2) {
  using M = TestType;
  std::mt19937_64 rng(20170109);
  for (int k = 0; k < 50; ++k) {
    INFO("case " << k);
    const Gaussian<M> g = test::random_gaussian<M>(rng, 0.01, 0.3);
    for (const int count : {2, 3}) {
      INFO(count << " copies");
      const std::vector<Gaussian<M>> copies(static_cast<std::size_t>(count), g);
      // From the common mean (no step at all), and from a start 0.3 away (Gauss-Newton must come
      // back, and the covariance is evaluated at the converged mean).
      ProductOptions<M> from_elsewhere;
      from_elsewhere.initial = M::exp(g.mean(), test::random_tangent_of_norm<M>(rng, 0.3));
      for (const ProductOptions<M>& options : {ProductOptions<M>{}, from_elsewhere}) {
        const Estimate<M> p = product<M>(copies, options);
        CHECK(p.report.converged);
        CHECK(M::distance(p.gaussian.mean(), g.mean()) < 1e-10);
        CHECK_THAT(dense(p.gaussian.covariance()), IsNear(g.covariance() / count, 1e-10));
      }
    }
  }
}

}  // namespace
}  // namespace riemlab
