// Weighted maximum likelihood estimate of a Riemannian Gaussian (paper eq. 7; Table II row 1).
//
// Gauss-Newton with eps = [Log_mu(x_i)], W = diag(h_i Sigma^-1), J = -I per block gives
//   Delta = sum_i h_i Log_mu(x_i) / sum_i h_i,   mu <- Exp_mu(Delta),
// and after convergence Sigma = sum_i h_i Log_mu(x_i) Log_mu(x_i)^T / sum_i h_i.
#pragma once

#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/manifold/batch.hpp"
#include "engine/manifold/simd_sphere2.hpp"

namespace riemlab {

// How a covariance estimate is kept away from singular (documented in README):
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
      case Kind::MinEigenvalue: return sigma + lambda * Mat::Identity();
    }
    return sigma;
  }
};

template <Manifold M>
struct MleOptions {
  GaussNewtonOptions gauss_newton{};
  Regularization regularization{};
  std::optional<typename M::Point> initial;  // start of the iteration; default: the first point
                                             // with positive weight
};

namespace detail {

// Checks the weights (empty = uniform) and returns them normalised to sum to 1.
inline std::vector<double> normalised_weights(std::span<const double> weights, std::size_t n,
                                              std::string_view operation) {
  if (n == 0) throw DataError(std::string(operation) + ": no data points");
  if (weights.empty()) return std::vector<double>(n, 1.0 / static_cast<double>(n));
  if (weights.size() != n)
    throw DimensionError(std::string(operation) + ": " + std::to_string(weights.size()) +
                         " weights for " + std::to_string(n) + " points");
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(weights[i] >= 0.0) || !std::isfinite(weights[i]))
      throw DataError(std::string(operation) + ": weight " + std::to_string(i) + " is " +
                      format(weights[i]) + " (weights must be finite and >= 0)");
    total += weights[i];
  }
  if (!(total > 0.0)) throw DataError(std::string(operation) + ": the weights sum to zero");
  std::vector<double> h(weights.begin(), weights.end());
  for (double& w : h) w /= total;
  return h;
}

// logs[i] = Log_mu(x_i) for every i with h_i != 0 (the others are left as they are), for points
// x_i already checked and projected. On S^2 the vectorised kernel (manifold/simd_sphere2.hpp)
// computes whole blocks; the lanes it flags (x_i at mu or at its antipode) go to
// MapsAt::log_unchecked, which returns 0 or raises the cut-locus DomainError. Either way
// logs[i] is bit for bit at.log_unchecked(x[i]).
template <Manifold M>
void logs_at(const MapsAt<M>& at, std::span<const typename M::Point> x, std::span<const double> h,
             std::span<typename M::Tangent> logs) {
  if constexpr (std::is_same_v<M, Sphere2>) {
    double flags[simd::kBlock];
    for (std::size_t b = 0; b < x.size(); b += simd::kBlock) {
      const std::size_t m = std::min(simd::kBlock, x.size() - b);
      if (!simd::s2_log_block(at.rotation().data(), x[b].data(), logs[b].data(), m, false, flags))
        continue;
      for (std::size_t j = 0; j < m; ++j)
        if (flags[j] != 0.0 && h[b + j] != 0.0) logs[b + j] = at.log_unchecked(x[b + j]);
    }
  } else {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (h[i] != 0.0) logs[i] = at.log_unchecked(x[i]);
  }
}

}  // namespace detail

template <Manifold M>
Estimate<M> mle(std::span<const typename M::Point> points, std::span<const double> weights = {},
                const MleOptions<M>& options = {}) {
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;
  constexpr std::string_view op = "mle";
  detail::check_options(options.gauss_newton, op);
  const std::vector<double> h = detail::normalised_weights(weights, points.size(), op);
  std::vector<Point> x(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // The message with the index is built only for a bad point (re-checking it throws the same
    // DomainError with the full context); building it for every point cost more than the check.
    try {
      M::check_point(points[i], "mle: data point");
    } catch (const DomainError&) {
      M::check_point(points[i], "mle: data point " + std::to_string(i));
      throw;
    }
    x[i] = M::project(points[i]);
  }

  Point mu;
  if (options.initial) {
    M::check_point(*options.initial, "mle: initial estimate");
    mu = M::project(*options.initial);
  } else {
    std::size_t first = 0;
    while (h[first] == 0.0) ++first;
    mu = x[first];
  }

  // The x_i were checked above: Log_mu is taken without re-checking them (MapsAt::log_unchecked),
  // with what depends on mu alone (R_e^mu on S^2) computed once per iteration, and on S^2 by the
  // vectorised kernel (detail::logs_at). The sums run in index order, as a plain loop would.
  std::vector<Tangent> logs(x.size(), Tangent::Zero());
  ConvergenceReport report;
  for (;;) {
    const MapsAt<M> at(mu);
    detail::logs_at<M>(at, x, h, logs);
    Tangent delta = Tangent::Zero();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (h[i] != 0.0) delta += h[i] * logs[i];
    // The step is recorded first: a non-finite one raises record_step's ConvergenceError (Exp
    // would raise a DomainError for it).
    const bool done = detail::record_step(report, delta.norm(), options.gauss_newton, op);
    mu = at.exp(delta);
    if (done) break;
  }
  detail::finish(report, options.gauss_newton, op);

  Matrix sigma = Matrix::Zero();
  detail::logs_at<M>(MapsAt<M>(mu), x, h, logs);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (h[i] == 0.0) continue;
    const Tangent& v = logs[i];
    sigma += h[i] * v * v.transpose();
  }
  sigma = options.regularization.apply(sigma);
  try {
    return {Gaussian<M>(mu, sigma), std::move(report)};
  } catch (const CovarianceError& e) {
    throw CovarianceError(std::string("mle: the estimated covariance is singular (degenerate "
                                      "data: points all equal, or fewer than the dimension "
                                      "allows); use a regularization. ") + e.what());
  }
}

template <Manifold M>
Estimate<M> mle(const std::vector<typename M::Point>& points,
                const std::vector<double>& weights = {}, const MleOptions<M>& options = {}) {
  return mle<M>(std::span<const typename M::Point>(points), std::span<const double>(weights),
                options);
}

}  // namespace riemlab

#include "engine/instantiations/mle_extern.hpp"
