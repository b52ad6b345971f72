// On R^d Gaussian conditioning (eqs. 16-18) is the closed Gaussian form, with and without
// parallel transport (the identity there), for inputs that are one factor or several.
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

constexpr double kEuclideanTolerance = 1e-10;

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
