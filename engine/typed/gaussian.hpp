// The Riemannian Gaussian (eq. 6) on a manifold type known at compile time: a typed front end of
// the engine's Gaussian<Manifold> (gaussian/gaussian.hpp), with fixed-size mean, covariance and
// points. Every number is the run-time engine's.
#pragma once

#include <string>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/gaussian/gaussian.hpp"
#include "engine/manifold/static_manifold.hpp"
#include "engine/typed/runtime_manifold.hpp"

namespace riemlab {

template <class M>
class Gaussian {
 public:
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;
  using Runtime = riemlab::Gaussian<riemlab::Manifold>;
  static constexpr int kDim = M::kDim;

  // Validates both (Gaussian<Manifold>): throws DomainError or CovarianceError.
  Gaussian(const Point& mean, const Matrix& covariance)
      : Gaussian(Runtime(runtime_manifold<M>(), mean, covariance)) {}

  // A run-time Gaussian on this manifold (DimensionError for another).
  explicit Gaussian(Runtime g)
      : impl_(checked(std::move(g))),
        mean_(impl_.mean()),
        covariance_(impl_.covariance()),
        precision_(impl_.precision()) {}

  const Point& mean() const { return mean_; }
  const Matrix& covariance() const { return covariance_; }
  const Matrix& precision() const { return precision_; }
  double log_normalizer() const { return impl_.log_normalizer(); }
  const Runtime& runtime() const { return impl_; }

  double mahalanobis_squared(const Point& x) const { return impl_.mahalanobis_squared(x); }
  double log_density(const Point& x) const { return impl_.log_density(x); }
  double density(const Point& x) const { return impl_.density(x); }

  // A sample Exp_mu(L z), z ~ N(0, I), Sigma = L L^T.
  template <class Rng>
  Point sample(Rng& rng) const {
    return impl_.sample(rng);
  }

  // The same covariance moved by parallel transport to the new mean: R Sigma R^T (eqs. 15, 27).
  Gaussian transported_to(const Point& new_mean) const {
    return Gaussian(impl_.transported_to(new_mean));
  }

 private:
  static Runtime checked(Runtime g) {
    if (!(g.manifold() == runtime_manifold<M>()))
      throw DimensionError("Gaussian on " + M::name() + ": given a Gaussian on " +
                           g.manifold().name());
    return g;
  }

  Runtime impl_;
  Point mean_;
  Matrix covariance_;
  Matrix precision_;
};

namespace detail {

template <class M>
Estimate<M> typed(Estimate<riemlab::Manifold>&& e) {
  return {Gaussian<M>(std::move(e.gaussian)), std::move(e.report)};
}

}  // namespace detail
}  // namespace riemlab
