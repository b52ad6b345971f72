// The Riemannian Gaussian (paper eq. 6):
//   N_M(x; mu, Sigma) = ((2 pi)^d |Sigma|)^(-1/2) exp(-1/2 Log_mu(x)^T Sigma^-1 Log_mu(x)),
// with mu a point of the manifold and Sigma a covariance in the tangent space at mu.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <string_view>

#include "engine/errors.hpp"
#include "engine/linalg/cholesky.hpp"
#include "engine/manifold/batch.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab {

// A covariance is accepted as symmetric when |S - S^T| <= kSymmetryTolerance * max(1, |S|_max)
// entrywise; it is then symmetrised. It must be positive definite (a Cholesky factor exists).
inline constexpr double kSymmetryTolerance = 1e-9;

// What is wrong with a covariance that checked_covariance refuses.
enum class CovarianceDefect { kNonFinite, kAsymmetric, kNotPositiveDefinite };

// Throws the CovarianceError of a refused covariance, naming the matrix and what is wrong with it
// (the largest asymmetry, or the smallest eigenvalue). The cold path of checked_covariance,
// compiled once at dynamic size (covariance_error.cpp): an eigensolver instantiated for every
// matrix size only to word an error cost about 5 s of compiler time per file and size.
[[noreturn]] void throw_covariance_error(CovarianceDefect defect, const Eigen::MatrixXd& sigma,
                                         std::string_view context);

// Validates a covariance and returns its symmetric part; throws CovarianceError naming the matrix.
template <class Mat>
Mat checked_covariance(const Mat& sigma, std::string_view context) {
  if (!sigma.allFinite()) throw_covariance_error(CovarianceDefect::kNonFinite, sigma, context);
  const double scale = std::max(1.0, sigma.cwiseAbs().maxCoeff());
  const double asym = (sigma - sigma.transpose()).cwiseAbs().maxCoeff();
  if (asym > kSymmetryTolerance * scale)
    throw_covariance_error(CovarianceDefect::kAsymmetric, sigma, context);
  const Mat sym = 0.5 * (sigma + sigma.transpose());
  if (!Cholesky<Mat::RowsAtCompileTime>(sym).positive_definite())
    throw_covariance_error(CovarianceDefect::kNotPositiveDefinite, sigma, context);
  return sym;
}

template <Manifold M>
class Gaussian {
 public:
  using Manifold = M;
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;
  static constexpr int kDim = M::kDim;

  // Validates both: the mean must be on the manifold (it is then projected exactly onto it), the
  // covariance symmetric positive definite. Throws DomainError or CovarianceError.
  Gaussian(const Point& mean, const Matrix& covariance);

  const Point& mean() const { return mean_; }
  const Matrix& covariance() const { return covariance_; }
  const Matrix& precision() const { return precision_; }

  // log of ((2 pi)^d |Sigma|)^(-1/2), the constant term of eq. (6).
  double log_normalizer() const { return log_normalizer_; }

  // Log_mu(x)^T Sigma^-1 Log_mu(x).
  double mahalanobis_squared(const Point& x) const {
    const Tangent v = at_mean_.log(x);  // M::log(mean_, x), with R_e^mu etc. computed once
    return v.dot(precision_ * v);
  }

  double log_density(const Point& x) const {
    return log_normalizer_ - 0.5 * mahalanobis_squared(x);
  }
  double density(const Point& x) const { return std::exp(log_density(x)); }

  // A sample Exp_mu(L z), z ~ N(0, I), Sigma = L L^T.
  template <class Rng>
  Point sample(Rng& rng) const {
    std::normal_distribution<double> normal;
    Tangent z;
    for (int i = 0; i < kDim; ++i) z[i] = normal(rng);
    return at_mean_.exp(Tangent(cholesky_.lower() * z));
  }

  // The same covariance moved by parallel transport to the new mean: R Sigma R^T (eqs. 15, 27).
  Gaussian transported_to(const Point& new_mean) const {
    const Matrix r = M::transport(mean_, new_mean);
    return Gaussian(new_mean, r * covariance_ * r.transpose());
  }

 private:
  // "Gaussian on <M>", built once per manifold type rather than at every construction.
  static const std::string& context() {
    static const std::string name = "Gaussian on " + M::name();
    return name;
  }
  static Point validated_mean(const Point& mean) {
    static const std::string mean_context = context() + ": mean";
    M::check_point(mean, mean_context);
    return M::project(mean);
  }

  Point mean_;
  MapsAt<M> at_mean_;  // Log and Exp at the mean
  Matrix covariance_;
  Cholesky<kDim> cholesky_;
  Matrix precision_;
  double log_normalizer_ = 0.0;
};

// Outside the class, so that it is not inline: for the manifolds declared in
// engine/instantiations/gaussian_extern.hpp it is compiled once, there, not in every
// translation unit that makes a Gaussian.
template <Manifold M>
Gaussian<M>::Gaussian(const Point& mean, const Matrix& covariance)
    : mean_(validated_mean(mean)),
      at_mean_(mean_),
      covariance_(checked_covariance(covariance, context())),
      cholesky_(covariance_) {
  precision_ = cholesky_.inverse();
  log_normalizer_ = -0.5 * (kDim * std::log(2.0 * std::numbers::pi) + cholesky_.log_determinant());
}

}  // namespace riemlab

#include "engine/instantiations/gaussian_extern.hpp"
