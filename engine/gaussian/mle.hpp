// Weighted maximum likelihood estimate of a Riemannian Gaussian (paper eq. 7; Table II row 1).
//
// Gauss-Newton with eps = [Log_mu(x_i)], W = diag(h_i Sigma^-1), J = -I per block gives
//   Delta = sum_i h_i Log_mu(x_i) / sum_i h_i,   mu <- Exp_mu(Delta),
// and after convergence Sigma = sum_i h_i Log_mu(x_i) Log_mu(x_i)^T / sum_i h_i, regularised.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "engine/gaussian/covariance.hpp"
#include "engine/gaussian/gauss_newton.hpp"

namespace riemlab {

template <class M>
struct MleOptions {
  GaussNewtonOptions gauss_newton{};
  Regularization regularization{};
  std::optional<typename M::Point> initial;  // start of the iteration; default: the first point
                                             // with positive weight
};

// The MLE of the points (the columns of `points`, ambient_dim() x N) with the given weights
// (empty: uniform; else one per point, finite, >= 0, not all 0). Throws DimensionError,
// DomainError (a point off the manifold, naming its index), DataError (no points, bad weights),
// ConvergenceError, CovarianceError (degenerate data without regularisation).
Estimate<Manifold> mle(const Manifold& m, ConstMatrixRef points,
                       std::span<const double> weights = {},
                       const MleOptions<Manifold>& options = {});

namespace detail {

// The weights (empty = uniform) checked and normalised to sum to 1.
std::vector<double> normalised_weights(std::span<const double> weights, std::size_t n,
                                       std::string_view operation);

// The points checked (DomainError naming `operation` and the index) and projected exactly onto
// the manifold.
Eigen::MatrixXd validated_points(const Manifold& m, ConstMatrixRef points,
                                 std::string_view operation);

// The Gauss-Newton of Table II row 1 on validated points x with normalised weights h, from
// `start`, then the regularised covariance: mle() and the M step of EM.
Estimate<Manifold> weighted_mle(const Manifold& m, ConstMatrixRef x, std::span<const double> h,
                                ConstVectorRef start, const GaussNewtonOptions& gauss_newton,
                                const Regularization& regularization, std::string_view operation);

}  // namespace detail
}  // namespace riemlab
