// On R^d every operation of the paper reduces to its closed Euclidean form (the paper's starting
// point, Sec. III): the log-density (eq. 6), the weighted MLE (eq. 7), the product in
// information form (eqs. 12-15). Products of Euclidean factors are checked too: their Gauss-Newton
// loops must stop after one step at the closed form.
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
    const typename M::Matrix sigma = Eigen::MatrixXd(information).inverse();  // one LU to compile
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

}  // namespace
}  // namespace riemlab
