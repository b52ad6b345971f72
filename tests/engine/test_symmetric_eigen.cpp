// symmetric_eigen (engine/linalg/symmetric_eigen.hpp): ascending eigenvalues, orthonormal
// eigenvectors that diagonalise the matrix, for 2x2, 3x3 and dynamic sizes, over random
// symmetric matrices and the degenerate ones (zero, a multiple of the identity, rank one).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab {
namespace {

template <int N>
void check_decomposition(const Eigen::Matrix<double, N, N>& m) {
  const SymmetricEigen<N> e = symmetric_eigen<N>(m);
  const Eigen::Index n = m.rows();
  REQUIRE(e.values.size() == n);
  REQUIRE(e.vectors.rows() == n);
  REQUIRE(e.vectors.cols() == n);
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  for (Eigen::Index k = 1; k < n; ++k) CHECK(e.values[k - 1] <= e.values[k]);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  CHECK((e.vectors.transpose() * e.vectors - identity).cwiseAbs().maxCoeff() < 1e-12);
  const Eigen::MatrixXd rebuilt = e.vectors * e.values.asDiagonal() * e.vectors.transpose();
  CHECK((rebuilt - m).cwiseAbs().maxCoeff() < 1e-12 * scale);
}

template <int N>
Eigen::Matrix<double, N, N> random_symmetric(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, N, N> a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = normal(rng);
  return a + a.transpose();
}

TEST_CASE("symmetric_eigen decomposes random symmetric matrices", "[linalg]") {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 200; ++trial) {
    check_decomposition<2>(random_symmetric<2>(rng, 2));
    check_decomposition<3>(random_symmetric<3>(rng, 3));
    check_decomposition<Eigen::Dynamic>(random_symmetric<Eigen::Dynamic>(rng, 1 + trial % 12));
  }
}

TEST_CASE("symmetric_eigen on degenerate matrices", "[linalg]") {
  check_decomposition<2>(Eigen::Matrix2d::Zero());
  check_decomposition<3>(4.0 * Eigen::Matrix3d::Identity());
  const Eigen::Vector3d u(1.0, -2.0, 0.5);
  check_decomposition<3>(u * u.transpose());
  CHECK(symmetric_eigen<3>(u * u.transpose()).values[2] == Approx(u.squaredNorm()));
  Eigen::Matrix2d diagonal = Eigen::Matrix2d::Zero();
  diagonal.diagonal() << 3.0, -1.0;
  const SymmetricEigen<2> e = symmetric_eigen<2>(diagonal);
  CHECK(e.values == Eigen::Vector2d(-1.0, 3.0));
  CHECK(std::abs(e.vectors(1, 0)) == 1.0);
  check_decomposition<Eigen::Dynamic>(Eigen::MatrixXd::Identity(1, 1));
}

}  // namespace
}  // namespace riemlab
