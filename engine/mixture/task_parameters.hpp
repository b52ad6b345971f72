// Task parameters (A, b) of a frame of reference (paper Sec. III-D, eqs. 26-27).
//
// A is a linear map of the tangent space at the origin e (a rotation, for a frame), b a point of
// the manifold (the frame's origin). Data or a Gaussian expressed in the frame ("local") are moved
// to the global frame by
//   mu_A,b    = Exp_b(A Log_e(mu))                                  (26)
//   Sigma_A,b = R (A Sigma A^T) R^T,  R = transport b -> mu_A,b      (27)
// A point moves like a mean; the inverse map, global -> local, is x = Exp_e(A^-1 Log_b(x_global)).
// On a product manifold A acts on the whole tangent vector (for R1 x S2: 3 x 3, time included).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/gaussian.hpp"
#include "engine/linalg/inverse.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

template <Manifold M>
class TaskParameters {
 public:
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;

  // Throws DomainError if b is not on the manifold, DataError if A is not finite or not
  // invertible (the local <-> global map must be one to one).
  TaskParameters(const Matrix& a, const Point& b);

  // The frame at b with A = I.
  static TaskParameters translation(const Point& b) { return TaskParameters(Matrix::Identity(), b); }

  const Matrix& a() const { return a_; }
  const Point& b() const { return b_; }

  // Local -> global for a point, eq. (26).
  Point to_global(const Point& local) const {
    M::check_point(local, "TaskParameters::to_global: point");
    return M::exp(b_, Tangent(a_ * M::log(M::origin(), M::project(local))));
  }
  // Global -> local, the inverse of eq. (26).
  Point to_local(const Point& global) const {
    M::check_point(global, "TaskParameters::to_local: point");
    return M::exp(M::origin(), Tangent(a_inverse_ * M::log(b_, M::project(global))));
  }

  // A Gaussian given in the frame, moved to the global frame: eqs. (26)-(27).
  Gaussian<M> to_global(const Gaussian<M>& local) const {
    const Point mu = M::exp(b_, Tangent(a_ * M::log(M::origin(), local.mean())));
    const Matrix r = M::transport(b_, mu);
    const Matrix sigma = r * a_ * local.covariance() * a_.transpose() * r.transpose();
    return Gaussian<M>(mu, 0.5 * (sigma + sigma.transpose()));
  }

  // Every component moved by (26)-(27); the priors are unchanged.
  Gmm<M> to_global(const Gmm<M>& local) const {
    std::vector<Gaussian<M>> moved;
    moved.reserve(local.size());
    for (const Gaussian<M>& g : local.components()) moved.push_back(to_global(g));
    return Gmm<M>(local.priors(), std::move(moved));
  }

 private:
  static Point checked_origin(const Point& b) {
    M::check_point(b, "TaskParameters on " + M::name() + ": origin b");
    return M::project(b);
  }

  Matrix a_;
  Point b_;
  Matrix a_inverse_;
};

// Outside the class, so that it is not inline: for the manifolds declared in
// engine/instantiations/task_parameters_extern.hpp it is compiled once, there.
template <Manifold M>
TaskParameters<M>::TaskParameters(const Matrix& a, const Point& b) : a_(a), b_(checked_origin(b)) {
  if (!a.allFinite())
    throw DataError("TaskParameters on " + M::name() + ": A " + format(a) + " is not finite");
  const std::optional<Eigen::MatrixXd> inverse = inverse_if_invertible(a);
  if (!inverse)
    throw DataError("TaskParameters on " + M::name() + ": A " + format(a) +
                    " is not invertible");
  a_inverse_ = *inverse;
}

}  // namespace riemlab

#include "engine/instantiations/task_parameters_extern.hpp"
