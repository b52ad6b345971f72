// Cholesky (engine/linalg/cholesky.hpp): L L^T = A with L lower triangular and a positive
// diagonal (which determines L), solves and inverses with small residuals, and the log-determinant
// against the eigenvalues; over random positive definite matrices of every size the engine uses
// (1 to 12, fixed and dynamic), badly conditioned ones, and the matrices it must refuse:
// indefinite, semidefinite, zero, non-finite.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "engine/linalg/cholesky.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab {
namespace {

// A random orthogonal matrix: Gram-Schmidt on standard normal columns.
Eigen::MatrixXd random_orthogonal(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd q(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd v(n);
    for (;;) {
      for (int i = 0; i < n; ++i) v[i] = normal(rng);
      for (int k = 0; k < j; ++k) v -= q.col(k).dot(v) * q.col(k);
      for (int k = 0; k < j; ++k) v -= q.col(k).dot(v) * q.col(k);  // twice is enough
      if (v.norm() > 1e-3) break;
    }
    q.col(j) = v.normalized();
  }
  return q;
}

// A random symmetric positive definite matrix Q diag(lambda) Q^T with eigenvalues from 1 down to
// 10^-decades (condition number 10^decades).
Eigen::MatrixXd random_spd(std::mt19937_64& rng, int n, double decades) {
  const Eigen::MatrixXd q = random_orthogonal(rng, n);
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = std::pow(10.0, n == 1 ? 0.0 : -decades * i / (n - 1));
  const Eigen::MatrixXd m = q * lambda.asDiagonal() * q.transpose();
  return 0.5 * (m + m.transpose());
}

// What Cholesky<N> computes for `a` and the right-hand sides `b`, copied to dynamic size, so that
// the checks below are compiled once rather than for each of the 13 sizes (which took the
// compiler 53 s and 1.9 GB).
struct Factorised {
  bool positive_definite;
  Eigen::MatrixXd lower, x, x0, inverse;
  double log_determinant;
};

template <int N>
Factorised factorise(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Cholesky<N> cholesky{Eigen::Matrix<double, N, N>(a)};
  const Eigen::Matrix<double, N, Eigen::Dynamic> rhs = b;
  const Eigen::Matrix<double, N, 1> first = b.col(0);
  return {cholesky.positive_definite(), cholesky.lower(), cholesky.solve(rhs),
          cholesky.solve(first), cholesky.inverse(), cholesky.log_determinant()};
}

using Factorise = Factorised (*)(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

void check_factorisation(const Eigen::MatrixXd& a, double condition, Factorise factorise) {
  const Eigen::Index n = a.rows();
  std::mt19937_64 rng(static_cast<unsigned>(n));
  std::normal_distribution<double> normal;
  Eigen::MatrixXd b(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) b(i, 0) = normal(rng), b(i, 1) = normal(rng);
  const Factorised f = factorise(a, b);
  REQUIRE(f.positive_definite);
  const Eigen::MatrixXd& l = f.lower;
  for (Eigen::Index i = 0; i < n; ++i) {
    CHECK(l(i, i) > 0.0);
    for (Eigen::Index j = i + 1; j < n; ++j) CHECK(l(i, j) == 0.0);
  }
  const double scale = a.cwiseAbs().maxCoeff();
  const double eps = std::numeric_limits<double>::epsilon();
  CHECK((l * l.transpose() - a).cwiseAbs().maxCoeff() <= 16 * n * eps * scale);

  // A X = B and A^-1: the backward error (residual) is small whatever the condition.
  CHECK((a * f.x - b).cwiseAbs().maxCoeff() <=
        64 * n * eps * scale * f.x.cwiseAbs().maxCoeff() + 64 * n * eps * b.cwiseAbs().maxCoeff());
  CHECK(f.x0 == f.x.col(0));  // a vector is solved as a one-column matrix
  CHECK((a * f.inverse - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() <=
        64 * n * eps * condition);

  // log |A| = the sum of the logs of the eigenvalues (the small ones carry a relative error of
  // about eps times the condition number in either computation).
  const double log_det = symmetric_eigen<Eigen::Dynamic>(a).values.array().log().sum();
  CHECK(std::abs(f.log_determinant - log_det) <=
        64 * n * eps * condition + 1e-14 * std::abs(log_det));
}

// Fixed sizes: those of R^1, S^2, S^3 and R^3, R3xS3 and the bimanual poses (each size is
// compiled separately; every size from 1 to 12 is checked at dynamic size below).
template <int N>
void check_size(std::mt19937_64& rng, double decades) {
  check_factorisation(random_spd(rng, N, decades), N == 1 ? 1.0 : std::pow(10.0, decades),
                      factorise<N>);
}

TEST_CASE("Cholesky factorises random positive definite matrices of fixed sizes", "[linalg]") {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 50; ++trial) {
    const double decades = 1.0 + trial % 4;
    check_size<1>(rng, decades);
    check_size<2>(rng, decades);
    check_size<3>(rng, decades);
    check_size<6>(rng, decades);
    check_size<12>(rng, decades);
  }
}

TEST_CASE("Cholesky at dynamic size, and badly conditioned matrices", "[linalg]") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 10; ++trial)
    for (int n = 1; n <= 12; ++n)
      check_factorisation(random_spd(rng, n, 3.0), n == 1 ? 1.0 : 1e3, factorise<Eigen::Dynamic>);
  // Condition 10^10: still accepted. Tiny and huge, but definite and finite.
  check_factorisation(random_spd(rng, 6, 10.0), 1e10, factorise<6>);
  check_factorisation(1e-300 * Eigen::Matrix3d::Identity(), 1.0, factorise<3>);
  check_factorisation(1e150 * Eigen::Matrix3d::Identity(), 1.0, factorise<3>);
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
