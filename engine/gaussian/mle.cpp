// The weighted MLE of Table II row 1 (mle.hpp).
#include "engine/gaussian/mle.hpp"

#include <algorithm>
#include <string>

namespace riemlab {
namespace detail {

std::vector<double> normalised_weights(std::span<const double> weights, std::size_t n,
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

Eigen::MatrixXd validated_points(const Manifold& m, ConstMatrixRef points,
                                 std::string_view operation) {
  m.check_point_size(points.rows(), std::string(operation) + ": data points");
  const std::string context = std::string(operation) + ": data point";
  Eigen::MatrixXd x(points.rows(), points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    // The message with the index is built only for a bad point (re-checking it throws the same
    // DomainError with the full context); building it for every point cost more than the check.
    try {
      m.check_point(points.col(i), context);
    } catch (const DomainError&) {
      m.check_point(points.col(i), context + " " + std::to_string(i));
      throw;
    }
    m.project(points.col(i), x.col(i));
  }
  return x;
}

namespace {

// delta = sum_i w_i v_i over the columns v_i, in index order (plain loops: Eigen's expressions on
// a dynamic column per point cost more than the sum).
void weighted_sum(const Eigen::MatrixXd& v, std::span<const double> w, Eigen::VectorXd& delta) {
  const Eigen::Index d = v.rows();
  delta.setZero();
  double* out = delta.data();
  const double* col = v.data();
  for (std::size_t i = 0; i < w.size(); ++i, col += d)
    for (Eigen::Index r = 0; r < d; ++r) out[r] += w[i] * col[r];
}

// sigma += sum_i (w_i v_i) v_i^T over the columns v_i, in index order.
void weighted_scatter(const Eigen::MatrixXd& v, std::span<const double> w, Eigen::MatrixXd& sigma) {
  const Eigen::Index d = v.rows();
  const double* col = v.data();
  for (std::size_t i = 0; i < w.size(); ++i, col += d)
    for (Eigen::Index c = 0; c < d; ++c)
      for (Eigen::Index r = 0; r < d; ++r) sigma(r, c) += (w[i] * col[r]) * col[c];
}

// Gauss-Newton and the covariance on points that all have positive weight.
Estimate<Manifold> positive_weighted_mle(const Manifold& m, ConstMatrixRef x,
                                         std::span<const double> w, ConstVectorRef start,
                                         const GaussNewtonOptions& gauss_newton,
                                         const Regularization& regularization,
                                         std::string_view operation) {
  // Log_mu of every point with what depends on mu alone (R_e^mu on S^2) computed once per
  // iteration, on S^2 by the vectorised kernel; the sums run in index order.
  const Eigen::Index n = x.cols();
  Eigen::MatrixXd logs(m.dim(), n);
  Eigen::VectorXd mu = start, delta(m.dim());
  ConvergenceReport report;
  for (;;) {
    const MapsAt<Manifold> at(m, mu);
    at.log_columns(x, logs, false, operation);
    weighted_sum(logs, w, delta);
    // The step is recorded first: a non-finite one raises record_step's ConvergenceError (Exp
    // would raise a DomainError for it).
    const bool done = record_step(report, delta.norm(), gauss_newton, operation);
    mu = at.exp(delta);
    if (done) break;
  }
  finish(report, gauss_newton, operation);

  MapsAt<Manifold>(m, mu).log_columns(x, logs, false, operation);
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(m.dim(), m.dim());
  weighted_scatter(logs, w, sigma);
  return {Gaussian<Manifold>(m, mu, regularization.apply(sigma)), std::move(report)};
}

}  // namespace

Estimate<Manifold> weighted_mle(const Manifold& m, ConstMatrixRef x, std::span<const double> h,
                                ConstVectorRef start, const GaussNewtonOptions& gauss_newton,
                                const Regularization& regularization, std::string_view operation) {
  if (std::find(h.begin(), h.end(), 0.0) == h.end())
    return positive_weighted_mle(m, x, h, start, gauss_newton, regularization, operation);
  // The points of zero weight take no part: the others, in order (the sums then run as a loop
  // skipping the zeros would).
  std::vector<Eigen::Index> kept;
  std::vector<double> w;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i] != 0.0) kept.push_back(static_cast<Eigen::Index>(i)), w.push_back(h[i]);
  Eigen::MatrixXd y(x.rows(), static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) y.col(k) = x.col(kept[k]);
  return positive_weighted_mle(m, y, w, start, gauss_newton, regularization, operation);
}

}  // namespace detail

Estimate<Manifold> mle(const Manifold& m, ConstMatrixRef points, std::span<const double> weights,
                       const MleOptions<Manifold>& options) {
  constexpr std::string_view op = "mle";
  detail::check_options(options.gauss_newton, op);
  const std::vector<double> h = detail::normalised_weights(weights, points.cols(), op);
  const Eigen::MatrixXd x = detail::validated_points(m, points, op);
  Eigen::VectorXd start;
  if (options.initial) {
    m.check_point_size(options.initial->size(), "mle: initial estimate");
    m.check_point(*options.initial, "mle: initial estimate");
    start = m.project(*options.initial);
  } else {
    std::size_t first = 0;
    while (h[first] == 0.0) ++first;
    start = x.col(static_cast<Eigen::Index>(first));
  }
  try {
    return detail::weighted_mle(m, x, h, start, options.gauss_newton, options.regularization, op);
  } catch (const CovarianceError& e) {
    throw CovarianceError(std::string("mle: the estimated covariance is singular (degenerate "
                                      "data: points all equal, or fewer than the dimension "
                                      "allows); use a regularization. ") + e.what());
  }
}

}  // namespace riemlab
