// Functions of a symmetric matrix through its eigendecomposition: f(S) = Q diag(f(l)) Q^T for
// S = Q diag(l) Q^T (symmetric_eigen.hpp). The square root, its inverse, the exponential and the
// logarithm of the SPD factor (engine/manifold/spd_factor.cpp) are each one symmetric
// eigendecomposition, never a general expm or logm: with Q orthogonal to working precision, the
// result is within a few ulps of max |f(l_k)| of the exact f of the computed eigenvalues.
#pragma once

#include <Eigen/Core>

#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab {

// a = (a + a^T) / 2, exactly symmetric (a symmetric a is left as it is).
template <class Derived>
void symmetrize(Eigen::MatrixBase<Derived>& a) {
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = j + 1; i < a.rows(); ++i) {
      const double mean = 0.5 * (a(i, j) + a(j, i));
      a(i, j) = mean;
      a(j, i) = mean;
    }
}

// Q diag(f(l)) Q^T, symmetrised.
template <int N, class F>
Eigen::Matrix<double, N, N> spectral_function(const SymmetricEigen<N>& e, F f) {
  const Eigen::Matrix<double, N, 1> fl = e.values.unaryExpr(f);
  Eigen::Matrix<double, N, N> out = e.vectors * fl.asDiagonal() * e.vectors.transpose();
  symmetrize(out);
  return out;
}

}  // namespace riemlab
