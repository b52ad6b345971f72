// What the SPD tests (test_spd_*.cpp) share: points of SPD(n) as matrices and back, random
// points of a given condition number and scale, and the test side's own closed forms, written
// from docs/conventions.md ("SPD(n)") rather than taken from the factor: f(S) = Q f(l) Q^T from a
// symmetric eigendecomposition, the Mandel coordinates in their documented order.
//
// Tolerances. The maps go through g^-1/2 x g^-1/2 and eigendecompositions, whose rounding is
// about 1e-16 of the largest eigenvalue: a result is accurate to about kappa * 1e-16 absolute in
// tangent coordinates, kappa the condition number of what was whitened (of g for x near g, of
// g^-1/2 x g^-1/2 for points far apart). Measured errors stay below 6 kappa eps over thousands of
// cases; the tests allow tolerance(kappa) = 1e-14 + 64 kappa eps.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::test::spd {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

inline double tolerance(double kappa) { return 1e-14 + 64.0 * kappa * kEps; }

// A point of SPD(n) (row-major entries) from a matrix, and back.
inline Eigen::VectorXd flat(const Eigen::MatrixXd& s) {
  const Eigen::Index n = s.rows();
  Eigen::VectorXd x(n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) x[i * n + j] = s(i, j);
  return x;
}
inline Eigen::MatrixXd matrix(const Eigen::VectorXd& x) {
  const auto n = static_cast<Eigen::Index>(std::lround(std::sqrt(double(x.size()))));
  Eigen::MatrixXd s(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) s(i, j) = x[i * n + j];
  return s;
}

// f(S) = Q diag(f(l)) Q^T for a symmetric S.
template <class F>
Eigen::MatrixXd function_of(const Eigen::MatrixXd& s, F f) {
  const SymmetricEigen<Eigen::Dynamic> e = symmetric_eigen<Eigen::Dynamic>(s);
  Eigen::VectorXd fl = e.values;
  for (double& v : fl) v = f(v);
  const Eigen::MatrixXd out = e.vectors * fl.asDiagonal() * e.vectors.transpose();
  return 0.5 * (out + out.transpose());
}
inline Eigen::MatrixXd sqrtm(const Eigen::MatrixXd& s) {
  return function_of(s, [](double l) { return std::sqrt(l); });
}
inline Eigen::MatrixXd inverse_sqrtm(const Eigen::MatrixXd& s) {
  return function_of(s, [](double l) { return 1.0 / std::sqrt(l); });
}
inline Eigen::MatrixXd expm(const Eigen::MatrixXd& s) {
  return function_of(s, [](double l) { return std::exp(l); });
}
inline Eigen::MatrixXd logm(const Eigen::MatrixXd& s) {
  return function_of(s, [](double l) { return std::log(l); });
}

// The (i, j) of each tangent coordinate: the diagonal, then superdiagonal 1, 2, ... (Mandel).
inline std::vector<std::pair<int, int>> mandel_order(int n) {
  std::vector<std::pair<int, int>> order;
  for (int i = 0; i < n; ++i) order.emplace_back(i, i);
  for (int k = 1; k < n; ++k)
    for (int i = 0; i + k < n; ++i) order.emplace_back(i, i + k);
  return order;
}
inline Eigen::VectorXd mandel(const Eigen::MatrixXd& w) {
  const auto order = mandel_order(static_cast<int>(w.rows()));
  Eigen::VectorXd v(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto [i, j] = order[k];
    v[k] = i == j ? w(i, i) : std::sqrt(2.0) * 0.5 * (w(i, j) + w(j, i));
  }
  return v;
}
inline Eigen::MatrixXd unmandel(const Eigen::VectorXd& v, int n) {
  const auto order = mandel_order(n);
  Eigen::MatrixXd w(n, n);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto [i, j] = order[k];
    w(i, j) = w(j, i) = i == j ? v[k] : v[k] / std::sqrt(2.0);
  }
  return w;
}

// Log_g(x) and Exp_g(u) written out (docs/conventions.md): mandel(logm(g^-1/2 x g^-1/2)) and
// g^1/2 expm(unmandel(u)) g^1/2, as matrices.
inline Eigen::VectorXd log_reference(const Eigen::MatrixXd& g, const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd w = inverse_sqrtm(g);
  return mandel(logm(w * x * w));
}
inline Eigen::MatrixXd exp_reference(const Eigen::MatrixXd& g, const Eigen::VectorXd& u) {
  const Eigen::MatrixXd r = sqrtm(g);
  return r * expm(unmandel(u, static_cast<int>(g.rows()))) * r;
}

// A random rotation (the eigenvectors of a random symmetric matrix).
inline Eigen::MatrixXd random_orthogonal(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n);
  for (double& v : a.reshaped()) v = normal(rng);
  return symmetric_eigen<Eigen::Dynamic>(a + a.transpose()).vectors;
}

// A random n x n SPD matrix with eigenvalues scale * condition^t, t = 0 and 1 for the extreme
// ones and uniform in between for the others, in a random orientation.
inline Eigen::MatrixXd random_spd(int n, std::mt19937_64& rng, double condition = 10.0,
                                  double scale = 1.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd l(n);
  for (int i = 0; i < n; ++i)
    l[i] = scale * std::pow(condition, i == 0 ? 0.0 : i == n - 1 ? 1.0 : u(rng));
  const Eigen::MatrixXd q = random_orthogonal(n, rng);
  const Eigen::MatrixXd s = q * l.asDiagonal() * q.transpose();
  return 0.5 * (s + s.transpose());
}

// A random tangent vector of the given length.
inline Eigen::VectorXd random_direction(int d, std::mt19937_64& rng, double length) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(d);
  for (double& x : v) x = normal(rng);
  return length * v / v.norm();
}

// The condition number of a symmetric positive definite matrix.
inline double condition(const Eigen::MatrixXd& s) {
  const Eigen::VectorXd l = symmetric_eigen<Eigen::Dynamic>(s).values;
  return l[l.size() - 1] / l[0];
}

// The determinant by Gaussian elimination with partial pivoting (test-side, for small matrices).
inline double determinant(Eigen::MatrixXd a) {
  const Eigen::Index n = a.rows();
  double det = 1.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index p = k;
    for (Eigen::Index i = k + 1; i < n; ++i)
      if (std::abs(a(i, k)) > std::abs(a(p, k))) p = i;
    if (a(p, k) == 0.0) return 0.0;
    if (p != k) {
      a.row(k).swap(a.row(p));
      det = -det;
    }
    det *= a(k, k);
    for (Eigen::Index i = k + 1; i < n; ++i) a.row(i) -= a(i, k) / a(k, k) * a.row(k);
  }
  return det;
}

}  // namespace riemlab::test::spd
