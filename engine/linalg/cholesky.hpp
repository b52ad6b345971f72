// The Cholesky factorisation A = L L^T of a symmetric positive definite matrix, and solves with
// it: the covariance check and the precision of the Riemannian Gaussian (eq. 6), the Gauss-Newton
// steps of the Gaussian product (eqs. 12-15) and of the conditioning (eqs. 16-18).
//
// Plain loops rather than Eigen's LLT, for the build: LLT instantiates its blocked (level-3)
// algorithm for every matrix size, although matrices of at most 12 rows never run it, and that
// cost each translation unit about 1.5-2.5 s of compiler time and 80 MB per matrix size. This
// is the algorithm LLT runs at these sizes (the unblocked, left-looking one); only the order of
// the sums differs, by rounding.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace riemlab {

template <int N>  // the size, or Eigen::Dynamic
class Cholesky {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;

  Cholesky() = default;
  // Factorises the lower triangle of `a` (its upper triangle is not read).
  template <class A>
  explicit Cholesky(const Eigen::MatrixBase<A>& a) {
    compute(a);
  }

  // Factorises again, reusing the storage when the size is unchanged (no allocation).
  template <class A>
  void compute(const Eigen::MatrixBase<A>& a) {
    const Eigen::Index n = a.rows();
    lower_.setZero(n, n);
    positive_definite_ = true;
    for (Eigen::Index j = 0; j < n; ++j) {
      double pivot = a(j, j);
      for (Eigen::Index k = 0; k < j; ++k) pivot -= lower_(j, k) * lower_(j, k);
      if (!(pivot > 0.0) || !std::isfinite(pivot)) {  // not positive definite, or not finite
        positive_definite_ = false;
        lower_.setConstant(std::numeric_limits<double>::quiet_NaN());  // every solve is NaN
        return;
      }
      const double root = std::sqrt(pivot);
      lower_(j, j) = root;
      for (Eigen::Index i = j + 1; i < n; ++i) {
        double sum = a(i, j);
        for (Eigen::Index k = 0; k < j; ++k) sum -= lower_(i, k) * lower_(j, k);
        lower_(i, j) = sum / root;
      }
    }
  }

  // False when A is not positive definite to working precision (a pivot was not > 0) or not
  // finite; lower() and every solve are then NaN.
  bool positive_definite() const { return positive_definite_; }

  // L: lower triangular with a positive diagonal, zero above it.
  const Matrix& lower() const { return lower_; }

  // X with A X = B: L Y = B by forward substitution, then L^T X = Y by back substitution.
  template <class B>
  Eigen::Matrix<double, N, B::ColsAtCompileTime> solve(const Eigen::MatrixBase<B>& b) const {
    Eigen::Matrix<double, N, B::ColsAtCompileTime> x = b;
    solve_in_place(x);
    return x;
  }

  // The same, overwriting B with X (no allocation).
  template <class X>
  void solve_in_place(X&& x) const {
    const Eigen::Index n = lower_.rows();
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      for (Eigen::Index i = 0; i < n; ++i) {
        double sum = x(i, c);
        for (Eigen::Index k = 0; k < i; ++k) sum -= lower_(i, k) * x(k, c);
        x(i, c) = sum / lower_(i, i);
      }
      for (Eigen::Index i = n - 1; i >= 0; --i) {
        double sum = x(i, c);
        for (Eigen::Index k = i + 1; k < n; ++k) sum -= lower_(k, i) * x(k, c);
        x(i, c) = sum / lower_(i, i);
      }
    }
  }

  // A^-1 into `out` (resized if needed).
  template <class Out>
  void inverse_into(Out& out) const {
    out.setIdentity(lower_.rows(), lower_.cols());
    solve_in_place(out);
  }

  // A^-1.
  Matrix inverse() const { return solve(Matrix::Identity(lower_.rows(), lower_.cols())); }

  // log |A| = 2 sum_i log L_ii.
  double log_determinant() const { return 2.0 * lower_.diagonal().array().log().sum(); }

 private:
  Matrix lower_;
  bool positive_definite_ = true;
};

}  // namespace riemlab
