// On R^d every operation of the paper reduces to its closed Euclidean form (the paper's starting
// point, Sec. III): the log-density (eq. 6), the weighted MLE (eq. 7), the product in
// information form (eqs. 12-15). Products of Euclidean factors are checked too: their Gauss-Newton
// loops must stop after one step at the closed form. The checks for one manifold; the test files
// test_euclidean_forms.cpp (R^3, R^1 x R^2) and test_euclidean_forms_6d.cpp (R^2 x R^1 x R^3) run
// them, apart so that each compiles in under 800 MB.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/linalg/symmetric_eigen.hpp"
#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab::test::euclidean {

constexpr double kEuclideanTolerance = 1e-10;

// A symmetric positive definite matrix's inverse and log-determinant from its eigen decomposition:
// independent of the engine's Cholesky, and compiled once (symmetric_eigen.cpp) rather than an
// Eigen factorisation per test file.
inline Eigen::MatrixXd spd_inverse(const Eigen::MatrixXd& s) {
  const SymmetricEigen<Eigen::Dynamic> e = symmetric_eigen<Eigen::Dynamic>(s);
  return e.vectors * e.values.cwiseInverse().asDiagonal() * e.vectors.transpose();
}
inline double spd_log_determinant(const Eigen::MatrixXd& s) {
  return symmetric_eigen<Eigen::Dynamic>(s).values.array().log().sum();
}

// The log-density is the closed form.
template <StaticManifold M>
void check_log_density() {
  constexpr int d = M::kDim;
  std::mt19937_64 rng(20170110);
  for (int k = 0; k < 100; ++k) {
    const Gaussian<M> g = test::random_gaussian<M>(rng, 0.1, 2.0);
    const typename M::Point x = test::random_point<M>(rng);
    const Eigen::VectorXd diff = (x - g.mean()).template cast<double>();
    const Eigen::MatrixXd sigma = g.covariance();
    const double closed = -0.5 * (d * std::log(2.0 * std::numbers::pi) +
                                  spd_log_determinant(sigma) + diff.dot(spd_inverse(sigma) * diff));
    CHECK(g.log_density(x) == Approx(closed).margin(kEuclideanTolerance).epsilon(0));
  }
}

// The weighted MLE is the weighted sample mean and covariance.
template <StaticManifold M>
void check_mle() {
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

// The product is the information-form closed form: the precisions add.
template <StaticManifold M>
void check_product() {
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
    const typename M::Matrix sigma = spd_inverse(information);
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

}  // namespace riemlab::test::euclidean
