// The eigen decomposition of a small symmetric matrix: the axes and variances of a covariance
// ellipse, and the checks that bound a covariance's eigenvalues.
//
// Eigen's SelfAdjointEigenSolver, compiled once (symmetric_eigen.cpp) for 2x2, 3x3 and
// dynamic-size matrices: instantiating the solver costs a translation unit about 5 s of compiler
// time and 300 MB, so the app and the tests call these instead. The values are the solver's own,
// bit for bit.
#pragma once

#include <Eigen/Core>

namespace riemlab {

template <int N>
struct SymmetricEigen {
  Eigen::Matrix<double, N, 1> values;   // ascending
  Eigen::Matrix<double, N, N> vectors;  // column k: the unit eigenvector of values[k]
};

// m must be symmetric (only its lower triangle is read). Defined for N = 2, 3 and Eigen::Dynamic.
template <int N>
SymmetricEigen<N> symmetric_eigen(const Eigen::Matrix<double, N, N>& m);

}  // namespace riemlab
