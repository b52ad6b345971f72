// The Riemannian Gaussian (paper eq. 6):
//   N_M(x; mu, Sigma) = ((2 pi)^d |Sigma|)^(-1/2) exp(-1/2 Log_mu(x)^T Sigma^-1 Log_mu(x)),
// with mu a point of the manifold and Sigma a covariance in the tangent space at mu.
//
// Gaussian<Manifold> is the engine's: a Gaussian on a manifold chosen at run time
// (manifold.hpp). Gaussian<M> for a compile-time type M (S2, Product<R1, S2>, ...) is its typed
// front end (engine/typed/gaussian.hpp); Estimate<M> and the other result types below serve both.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>

#include "engine/gaussian/covariance.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab {

template <class M>
class Gaussian;

template <>
class Gaussian<Manifold> {
 public:
  using Point = Eigen::VectorXd;
  using Tangent = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;

  // Validates both: the mean must be on the manifold (it is then projected exactly onto it), the
  // covariance symmetric positive definite, both of the manifold's sizes. Throws DimensionError,
  // DomainError or CovarianceError naming the value.
  Gaussian(const Manifold& manifold, ConstVectorRef mean, ConstMatrixRef covariance);

  const Manifold& manifold() const { return manifold_; }
  int dim() const { return manifold_.dim(); }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  const Eigen::MatrixXd& precision() const { return precision_; }
  // L with Sigma = L L^T, lower triangular.
  const Eigen::MatrixXd& cholesky_lower() const { return lower_; }
  // Log and Exp at the mean, prepared once.
  const MapsAt<Manifold>& at_mean() const { return at_mean_; }

  // log of ((2 pi)^d |Sigma|)^(-1/2), the constant term of eq. (6).
  double log_normalizer() const { return log_normalizer_; }

  // Log_mu(x)^T Sigma^-1 Log_mu(x); x is checked (size, on the manifold, not at the cut locus).
  double mahalanobis_squared(ConstVectorRef x) const;
  double log_density(ConstVectorRef x) const {
    return log_normalizer_ - 0.5 * mahalanobis_squared(x);
  }
  double density(ConstVectorRef x) const;

  // A sample Exp_mu(L z), z ~ N(0, I) drawn coordinate by coordinate from rng.
  template <class Rng>
  Eigen::VectorXd sample(Rng& rng) const {
    std::normal_distribution<double> normal;
    Eigen::VectorXd z(dim());
    for (int i = 0; i < dim(); ++i) z[i] = normal(rng);
    return at_mean_.exp(lower_ * z);
  }

  // The same covariance moved by parallel transport to the new mean: R Sigma R^T (eqs. 15, 27).
  Gaussian transported_to(ConstVectorRef new_mean) const;

 private:
  Manifold manifold_;
  Eigen::VectorXd mean_;
  MapsAt<Manifold> at_mean_;
  Eigen::MatrixXd covariance_;
  Eigen::MatrixXd lower_;
  Eigen::MatrixXd precision_;
  double log_normalizer_ = 0.0;
};

}  // namespace riemlab
