// Small work vectors without a heap allocation, and the quadratic form of eq. (6) in the order
// the S^2 kernels compute it.
#pragma once

#include <Eigen/Core>
#include <memory>

namespace riemlab {

// n doubles on the stack when n <= kStack (the tangent vectors of nearly every manifold), on the
// heap otherwise. vector() is an Eigen view of them, uninitialised.
class ScratchVector {
 public:
  static constexpr Eigen::Index kStack = 32;
  explicit ScratchVector(Eigen::Index n)
      : heap_(n > kStack ? std::make_unique<double[]>(n) : nullptr),
        map_(heap_ ? heap_.get() : stack_, n) {}
  ScratchVector(const ScratchVector&) = delete;
  ScratchVector& operator=(const ScratchVector&) = delete;

  Eigen::Map<Eigen::VectorXd>& vector() { return map_; }
  double* data() { return map_.data(); }

 private:
  double stack_[kStack];
  std::unique_ptr<double[]> heap_;
  Eigen::Map<Eigen::VectorXd> map_;
};

// v^T P v for a symmetric P (n x n, column-major) as w = P v row by row, each a sum left to
// right, then sum_i v_i w_i left to right: the association of the S^2 kernel
// (simd_sphere2.cpp, quadratic_body), so that a per-point log-density equals the batch's bit for
// bit.
inline double quadratic_form(const Eigen::MatrixXd& p, const double* v) {
  const Eigen::Index n = p.rows();
  double q = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    double w = p(i, 0) * v[0];
    for (Eigen::Index j = 1; j < n; ++j) w += p(i, j) * v[j];
    q = i == 0 ? v[0] * w : q + v[i] * w;
  }
  return q;
}

}  // namespace riemlab
