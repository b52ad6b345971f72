// What a covariance must be (symmetric positive definite, checked_covariance) and how an
// estimate keeps it so (Regularization). A covariance lives in the tangent space at its mean, in
// the basis of eq. (5).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string_view>

#include "engine/errors.hpp"
#include "engine/linalg/cholesky.hpp"

namespace riemlab {

// A covariance is accepted as symmetric when |S - S^T| <= kSymmetryTolerance * max(1, |S|_max)
// entrywise; it is then symmetrised. It must be positive definite (a Cholesky factor exists).
inline constexpr double kSymmetryTolerance = 1e-9;

// What is wrong with a covariance that checked_covariance refuses.
enum class CovarianceDefect { kNonFinite, kAsymmetric, kNotPositiveDefinite };

// Throws the CovarianceError of a refused covariance, naming the matrix and what is wrong with it
// (the largest asymmetry, or the smallest eigenvalue). The cold path of checked_covariance,
// compiled once (covariance_error.cpp).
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

// How a covariance estimate is kept away from singular:
//   None           the weighted sample covariance as is (may be singular: then CovarianceError)
//   Shrinkage      (1 - lambda) Sigma + lambda diag(Sigma)   (the reference library's SHRINKAGE)
//   MinEigenvalue  Sigma + lambda I (a floor of lambda under every eigenvalue)
struct Regularization {
  enum class Kind { None, Shrinkage, MinEigenvalue };
  Kind kind = Kind::None;
  double lambda = 0.0;

  static Regularization none() { return {}; }
  static Regularization shrinkage(double lambda) { return {Kind::Shrinkage, lambda}; }
  static Regularization min_eigenvalue(double lambda) { return {Kind::MinEigenvalue, lambda}; }

  template <class Mat>
  Mat apply(const Mat& sigma) const {
    switch (kind) {
      case Kind::None: return sigma;
      case Kind::Shrinkage:
        return (1.0 - lambda) * sigma + lambda * Mat(sigma.diagonal().asDiagonal());
      case Kind::MinEigenvalue:
        return sigma + lambda * Mat::Identity(sigma.rows(), sigma.cols());
    }
    return sigma;
  }
};

}  // namespace riemlab
