// Properties the paper states or relies on:
//   - Fig. 9 (Sec. III-C): conditioning on a Euclidean input with parallel transport puts the
//     conditioned means on one geodesic; without transport they leave it;
//   - the product (eqs. 12-15) of P identical Gaussians keeps the mean and divides the covariance
//     by P;
//   - on R^d every operation reduces to its closed Euclidean form (the paper's starting point,
//     Sec. III): log-density, weighted MLE, product in information form, Gaussian conditioning.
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

  // NOTES.md: with a Euclidean input the loop reaches the closed form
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

// ---- On R^d every operation is its closed Euclidean form ----------------------------------

constexpr double kEuclideanTolerance = 1e-10;

TEMPLATE_TEST_CASE("On R^d the log-density is the closed form", "[paper][euclidean]", R3,
                   (Product<R1, R2>), (Product<R2, R1, R3>)) {
  using M = TestType;
  constexpr int d = M::kDim;
  std::mt19937_64 rng(20170110);
  for (int k = 0; k < 100; ++k) {
    const Gaussian<M> g = test::random_gaussian<M>(rng, 0.1, 2.0);
    const typename M::Point x = test::random_point<M>(rng);
    const Eigen::VectorXd diff = (x - g.mean()).template cast<double>();
    const Eigen::MatrixXd sigma = g.covariance();
    const double closed = -0.5 * (d * std::log(2.0 * std::numbers::pi) +
                                  std::log(sigma.determinant()) + diff.dot(sigma.ldlt().solve(diff)));
    CHECK(g.log_density(x) == Approx(closed).margin(kEuclideanTolerance).epsilon(0));
  }
}

TEMPLATE_TEST_CASE("On R^d the weighted MLE is the weighted sample mean and covariance",
                   "[paper][euclidean]", R3, (Product<R1, R2>), (Product<R2, R1, R3>)) {
  using M = TestType;
  std::mt19937_64 rng(20170111);
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  for (int k = 0; k < 50; ++k) {
    std::vector<typename M::Point> x(20);
    std::vector<double> w(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = test::random_point<M>(rng);
      w[i] = weight(rng);
    }
    double total = 0.0;
    typename M::Point mean = M::Point::Zero();
    for (std::size_t i = 0; i < x.size(); ++i) {
      total += w[i];
      mean += w[i] * x[i];
    }
    mean /= total;
    typename M::Matrix cov = M::Matrix::Zero();
    for (std::size_t i = 0; i < x.size(); ++i) cov += w[i] * (x[i] - mean) * (x[i] - mean).transpose();
    cov /= total;

    const Estimate<M> e = mle<M>(x, w);
    CHECK(e.report.iterations <= 2);  // the first step lands on the mean, the second is ~0
    CHECK_THAT(dense(e.gaussian.mean()), IsNear(mean, kEuclideanTolerance));
    CHECK_THAT(dense(e.gaussian.covariance()), IsNear(cov, kEuclideanTolerance));
  }
}

TEMPLATE_TEST_CASE("On R^d the product is the information-form closed form", "[paper][euclidean]",
                   R3, (Product<R1, R2>), (Product<R2, R1, R3>)) {
  using M = TestType;
  std::mt19937_64 rng(20170112);
  for (int k = 0; k < 50; ++k) {
    std::vector<Gaussian<M>> factors;
    typename M::Matrix information = M::Matrix::Zero();
    typename M::Tangent weighted = M::Tangent::Zero();
    for (int p = 0; p < 3; ++p) {
      factors.push_back(test::random_gaussian<M>(rng, 0.1, 2.0));
      information += factors.back().precision();
      weighted += factors.back().precision() * factors.back().mean();
    }
    const typename M::Matrix sigma = information.inverse();
    for (const bool transport : {true, false}) {
      ProductOptions<M> options;
      options.parallel_transport = transport;  // the identity on R^d: no difference
      const Estimate<M> e = product<M>(factors, options);
      CHECK(e.report.iterations <= 2);
      CHECK_THAT(dense(e.gaussian.mean()), IsNear(sigma * weighted, kEuclideanTolerance));
      CHECK_THAT(dense(e.gaussian.covariance()), IsNear(sigma, kEuclideanTolerance));
    }
  }
}

// Gaussian conditioning in closed form: mu_O + S_OI S_II^-1 (x_I - mu_I), S_OO - S_OI S_II^-1 S_IO,
// with `in` and `out` the tangent (= point) coordinates of the input and output factors.
template <class P, std::size_t... In, class Rng>
void check_euclidean_conditioning(Rng& rng, const std::vector<int>& in, const std::vector<int>& out) {
  using C = Conditioner<P, In...>;
  for (int k = 0; k < 50; ++k) {
    const Gaussian<P> joint = test::random_gaussian<P>(rng, 0.1, 2.0);
    const typename C::Input::Point x_in = test::random_point<typename C::Input>(rng);
    const Eigen::VectorXd mu = joint.mean();
    const Eigen::MatrixXd s = joint.covariance();
    const auto n_in = static_cast<Eigen::Index>(in.size());
    const auto n_out = static_cast<Eigen::Index>(out.size());
    Eigen::VectorXd mu_i(n_in), mu_o(n_out);
    Eigen::MatrixXd s_ii(n_in, n_in), s_oi(n_out, n_in), s_oo(n_out, n_out);
    for (Eigen::Index a = 0; a < n_out; ++a) {
      mu_o[a] = mu[out[a]];
      for (Eigen::Index b = 0; b < n_out; ++b) s_oo(a, b) = s(out[a], out[b]);
      for (Eigen::Index b = 0; b < n_in; ++b) s_oi(a, b) = s(out[a], in[b]);
    }
    for (Eigen::Index a = 0; a < n_in; ++a) {
      mu_i[a] = mu[in[a]];
      for (Eigen::Index b = 0; b < n_in; ++b) s_ii(a, b) = s(in[a], in[b]);
    }
    const Eigen::VectorXd x_i = x_in.template cast<double>();
    const Eigen::VectorXd mean = mu_o + s_oi * s_ii.ldlt().solve(x_i - mu_i);
    const Eigen::MatrixXd cov = s_oo - s_oi * s_ii.ldlt().solve(s_oi.transpose());
    for (const bool transport : {true, false}) {
      ConditionOptions options;
      options.parallel_transport = transport;
      const auto e = C(joint, options)(x_in);
      CHECK(e.report.iterations <= 2);
      CHECK_THAT(dense(e.gaussian.mean()), IsNear(mean, kEuclideanTolerance));
      CHECK_THAT(dense(e.gaussian.covariance()), IsNear(cov, kEuclideanTolerance));
    }
  }
}

TEST_CASE("On R^d conditioning is the closed Gaussian form", "[paper][euclidean][conditioning]") {
  std::mt19937_64 rng(20170113);
  SECTION("R1 x R2, given the R1 factor") {
    check_euclidean_conditioning<Product<R1, R2>, 0>(rng, {0}, {1, 2});
  }
  SECTION("R2 x R1 x R3, given the R1 factor (an output split in two)") {
    check_euclidean_conditioning<Product<R2, R1, R3>, 1>(rng, {2}, {0, 1, 3, 4, 5});
  }
  SECTION("R2 x R1 x R3, given the R2 and R3 factors") {
    check_euclidean_conditioning<Product<R2, R1, R3>, 0, 2>(rng, {0, 1, 3, 4, 5}, {2});
  }
}

}  // namespace
}  // namespace riemlab
