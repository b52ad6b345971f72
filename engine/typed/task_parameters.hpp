// Task parameters (A, b) (eqs. 26-27) on a manifold type known at compile time: a typed front end
// of TaskParameters<Manifold> (mixture/task_parameters.hpp).
#pragma once

#include "engine/mixture/task_parameters.hpp"
#include "engine/typed/gmm.hpp"

namespace riemlab {

template <class M>
class TaskParameters {
 public:
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;
  using Runtime = riemlab::TaskParameters<riemlab::Manifold>;

  // Throws DomainError if b is not on the manifold, DataError if A is not finite or not
  // invertible (the local <-> global map must be one to one).
  TaskParameters(const Matrix& a, const Point& b)
      : impl_(runtime_manifold<M>(), a, b), a_(impl_.a()), b_(impl_.b()) {}

  // The frame at b with A = I.
  static TaskParameters translation(const Point& b) { return TaskParameters(Matrix::Identity(), b); }

  const Matrix& a() const { return a_; }
  const Point& b() const { return b_; }
  const Runtime& runtime() const { return impl_; }

  // Local -> global for a point, eq. (26); global -> local, its inverse.
  Point to_global(const Point& local) const { return impl_.to_global(local); }
  Point to_local(const Point& global) const { return impl_.to_local(global); }

  // A Gaussian (a GMM) given in the frame, moved to the global frame: eqs. (26)-(27).
  Gaussian<M> to_global(const Gaussian<M>& local) const {
    return Gaussian<M>(impl_.to_global(local.runtime()));
  }
  Gmm<M> to_global(const Gmm<M>& local) const { return Gmm<M>(impl_.to_global(local.runtime())); }

 private:
  Runtime impl_;
  Matrix a_;
  Point b_;
};

}  // namespace riemlab
