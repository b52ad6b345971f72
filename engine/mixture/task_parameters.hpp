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

#include "engine/mixture/gmm.hpp"

namespace riemlab {

template <class M>
class TaskParameters;

template <>
class TaskParameters<Manifold> {
 public:
  // Throws DimensionError for sizes that do not fit the manifold, DomainError if b is not on it,
  // DataError if A is not finite or not invertible (the local <-> global map must be one to one).
  TaskParameters(const Manifold& m, ConstMatrixRef a, ConstVectorRef b);

  // The frame at b with A = I.
  static TaskParameters translation(const Manifold& m, ConstVectorRef b);

  const Manifold& manifold() const { return manifold_; }
  const Eigen::MatrixXd& a() const { return a_; }
  const Eigen::VectorXd& b() const { return b_; }

  // Local -> global for a point, eq. (26); global -> local, its inverse.
  Eigen::VectorXd to_global(ConstVectorRef local) const;
  Eigen::VectorXd to_local(ConstVectorRef global) const;

  // A Gaussian given in the frame, moved to the global frame: eqs. (26)-(27).
  Gaussian<Manifold> to_global(const Gaussian<Manifold>& local) const;

  // Every component moved by (26)-(27); the priors are unchanged.
  Gmm<Manifold> to_global(const Gmm<Manifold>& local) const;

 private:
  Manifold manifold_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
  Eigen::MatrixXd a_inverse_;
};

}  // namespace riemlab
