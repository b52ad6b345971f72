// Cholesky (engine/linalg/cholesky.hpp): L L^T = A with L lower triangular and a positive
// diagonal, solves and inverses with small residuals, and the log-determinant, against Eigen's own
// factorisations (at dynamic size) as the independent reference; over random positive definite
// matrices of every size the engine uses (1 to 12), badly conditioned ones, and the matrices it
// must refuse: indefinite, semidefinite, zero, non-finite.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "engine/linalg/cholesky.hpp"

namespace riemlab {
namespace {

// A random symmetric positive definite matrix Q diag(lambda) Q^T with eigenvalues spread over
// `decades` orders of magnitude (condition number 10^decades).
Eigen::MatrixXd random_spd(std::mt19937_64& rng, int n, double decades) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
  const Eigen::MatrixXd q = a.householderQr().householderQ();
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = std::pow(10.0, n == 1 ? 0.0 : -decades * i / (n - 1));
  const Eigen::MatrixXd m = q * lambda.asDiagonal() * q.transpose();
  return 0.5 * (m + m.transpose());
}

template <int N>
void check_factorisation(const Eigen::MatrixXd& a, double condition) {
  using Matrix = Eigen::Matrix<double, N, N>;
  const Matrix fixed = a;
  const Cholesky<N> cholesky(fixed);
  REQUIRE(cholesky.positive_definite());
  const Matrix& l = cholesky.lower();
  const Eigen::Index n = a.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    CHECK(l(i, i) > 0.0);
    for (Eigen::Index j = i + 1; j < n; ++j) CHECK(l(i, j) == 0.0);
  }
  const double scale = a.cwiseAbs().maxCoeff();
  const double eps = std::numeric_limits<double>::epsilon();
  CHECK((l * l.transpose() - fixed).cwiseAbs().maxCoeff() <= 16 * n * eps * scale);

  // The same factor as Eigen's LLT, to rounding amplified by the condition number.
  const Eigen::MatrixXd eigen_l = Eigen::LLT<Eigen::MatrixXd>(a).matrixL();
  double difference = 0.0;  // (entry by entry: GCC 12 warns about a 1x1 copy to dynamic size)
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      difference = std::max(difference, std::abs(l(i, j) - eigen_l(i, j)));
  CHECK(difference <= 64 * n * eps * condition * eigen_l.cwiseAbs().maxCoeff());

  // A X = B and A^-1: the backward error (residual) is small whatever the condition.
  std::mt19937_64 rng(static_cast<unsigned>(n));
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, N, 2> b(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) b(i, 0) = normal(rng), b(i, 1) = normal(rng);
  const Eigen::Matrix<double, N, 2> x = cholesky.solve(b);
  CHECK((fixed * x - b).cwiseAbs().maxCoeff() <=
        64 * n * eps * scale * x.cwiseAbs().maxCoeff() + 64 * n * eps * b.cwiseAbs().maxCoeff());
  const Eigen::Matrix<double, N, 1> x0 = cholesky.solve(b.col(0));
  CHECK(x0 == x.col(0));  // a vector is solved as a one-column matrix
  const Matrix inverse = cholesky.inverse();
  CHECK((fixed * inverse - Matrix::Identity(n, n)).cwiseAbs().maxCoeff() <=
        64 * n * eps * condition);

  // log |A| against Eigen's LDLT (the sum of the logs of its pivots): the small pivots carry a
  // relative error of about eps times the condition number, in either factorisation.
  const double log_det = Eigen::LDLT<Eigen::MatrixXd>(a).vectorD().array().log().sum();
  CHECK(std::abs(cholesky.log_determinant() - log_det) <=
        64 * n * eps * condition + 1e-14 * std::abs(log_det));
}

template <int N>
void check_sizes(std::mt19937_64& rng, double decades) {
  const double condition = std::pow(10.0, decades);
  check_factorisation<N>(random_spd(rng, N, decades), N == 1 ? 1.0 : condition);
  if constexpr (N < 12) check_sizes<N + 1>(rng, decades);
}

TEST_CASE("Cholesky factorises random positive definite matrices of sizes 1 to 12", "[linalg]") {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 50; ++trial) check_sizes<1>(rng, 1.0 + trial % 4);
}

TEST_CASE("Cholesky at dynamic size, and badly conditioned matrices", "[linalg]") {
  std::mt19937_64 rng(7);
  for (int n = 1; n <= 12; ++n) check_factorisation<Eigen::Dynamic>(random_spd(rng, n, 3.0), 1e3);
  check_factorisation<6>(random_spd(rng, 6, 10.0), 1e10);  // condition 10^10: still accepted
  check_factorisation<3>(1e-300 * Eigen::Matrix3d::Identity(), 1.0);  // tiny but definite
  check_factorisation<3>(1e150 * Eigen::Matrix3d::Identity(), 1.0);   // huge but finite
}

TEST_CASE("Cholesky reads the lower triangle only", "[linalg]") {
  std::mt19937_64 rng(11);
  const Eigen::Matrix4d a = random_spd(rng, 4, 2.0);
  Eigen::Matrix4d garbage = a;
  garbage.triangularView<Eigen::StrictlyUpper>().setConstant(123.0);
  CHECK(Cholesky<4>(garbage).lower() == Cholesky<4>(a).lower());
}

template <int N>
void check_refused(const Eigen::Matrix<double, N, N>& a) {
  const Cholesky<N> cholesky(a);
  CHECK_FALSE(cholesky.positive_definite());
  CHECK(cholesky.lower().array().isNaN().all());
  CHECK(cholesky.solve(Eigen::Matrix<double, N, 1>::Ones(a.rows())).array().isNaN().all());
  CHECK(std::isnan(cholesky.log_determinant()));
}

TEST_CASE("Cholesky refuses what is not positive definite, and every solve is then NaN",
          "[linalg]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  check_refused<2>(Eigen::Matrix2d::Zero());
  check_refused<2>(Eigen::Vector2d(1.0, -1e-12).asDiagonal().toDenseMatrix());  // indefinite
  const Eigen::Vector3d u(1.0, 2.0, -0.5);
  check_refused<3>(u * u.transpose());  // rank one: a pivot of exactly 0 or just below
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(2, 2) = nan;
  check_refused<3>(m);
  m(2, 2) = inf;
  check_refused<3>(m);
  m = Eigen::Matrix3d::Identity();
  m(2, 0) = nan;  // an off-diagonal NaN reaches the last pivot
  check_refused<3>(m);
  check_refused<Eigen::Dynamic>(-Eigen::MatrixXd::Identity(5, 5));
  check_refused<Eigen::Dynamic>(Eigen::MatrixXd(1, 1).setConstant(nan));
}

}  // namespace
}  // namespace riemlab
