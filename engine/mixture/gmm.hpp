// A Gaussian mixture model on a Riemannian manifold (paper Sec. III-C, the equation before (19)):
//   P(x) = sum_i pi_i N_M(x; mu_i, Sigma_i),   pi_i >= 0,   sum_i pi_i = 1,
// each component a Riemannian Gaussian (6) with its covariance in the tangent space at its mean.
// Densities are combined in log space (log-sum-exp), so that a point far from every component
// gets a very negative log-density and well-defined responsibilities, never 0/0.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

// The priors must sum to 1 within this tolerance; they are then renormalised exactly.
inline constexpr double kPriorSumTolerance = 1e-6;

namespace detail {

// log(sum_k exp(a_k)), exact for values of any magnitude; -inf when every a_k is -inf.
inline double log_sum_exp(std::span<const double> a) {
  double top = -std::numeric_limits<double>::infinity();
  for (double v : a) top = std::max(top, v);
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (double v : a) sum += std::exp(v - top);
  return top + std::log(sum);
}

}  // namespace detail

template <Manifold M>
class Gmm {
 public:
  using Manifold = M;
  using Point = typename M::Point;

  // Validates: at least one component, one prior per component, priors finite and >= 0 summing to
  // 1 (within kPriorSumTolerance). Throws DataError or DimensionError naming the problem.
  Gmm(std::vector<double> priors, std::vector<Gaussian<M>> components)
      : priors_(std::move(priors)), components_(std::move(components)) {
    if (components_.empty()) throw DataError("Gmm on " + M::name() + ": no components");
    if (priors_.size() != components_.size())
      throw DimensionError("Gmm on " + M::name() + ": " + std::to_string(priors_.size()) +
                           " priors for " + std::to_string(components_.size()) + " components");
    double total = 0.0;
    for (std::size_t k = 0; k < priors_.size(); ++k) {
      if (!std::isfinite(priors_[k]) || priors_[k] < 0.0)
        throw DataError("Gmm on " + M::name() + ": prior " + std::to_string(k) + " is " +
                        format(priors_[k]) + " (priors must be finite and >= 0)");
      total += priors_[k];
    }
    if (!(std::abs(total - 1.0) <= kPriorSumTolerance))
      throw DataError("Gmm on " + M::name() + ": the priors sum to " + format(total) +
                      " (must be 1 within " + format(kPriorSumTolerance) + ")");
    for (double& p : priors_) p /= total;
  }

  std::size_t size() const { return components_.size(); }
  const std::vector<double>& priors() const { return priors_; }
  double prior(std::size_t k) const { return priors_.at(k); }
  const std::vector<Gaussian<M>>& components() const { return components_; }
  const Gaussian<M>& component(std::size_t k) const { return components_.at(k); }

  // log(pi_k N(x; mu_k, Sigma_k)) for every k into `out` (size K); returns their log-sum-exp,
  // log P(x). A zero prior gives -inf for its component and no NaN.
  double log_joint(const Point& x, std::span<double> out) const {
    if (out.size() != size())
      throw DimensionError("Gmm::log_joint: output of size " + std::to_string(out.size()) +
                           " for " + std::to_string(size()) + " components");
    for (std::size_t k = 0; k < size(); ++k)
      out[k] = std::log(priors_[k]) + components_[k].log_density(x);
    return detail::log_sum_exp(out);
  }

  // log P(x), eq. before (19), computed by log-sum-exp.
  double log_density(const Point& x) const {
    std::vector<double> terms(size());
    return log_joint(x, terms);
  }
  double density(const Point& x) const { return std::exp(log_density(x)); }

  // The posterior probability of every component given x: pi_k N_k(x) / P(x). They sum to 1.
  std::vector<double> responsibilities(const Point& x) const {
    std::vector<double> h(size());
    const double total = log_joint(x, h);
    for (double& v : h) v = std::exp(v - total);
    return h;
  }

  // The average log-likelihood (1/N) sum_n log P(x_n) of a data set. Throws DataError if empty.
  double average_log_likelihood(std::span<const Point> data) const {
    if (data.empty()) throw DataError("Gmm::average_log_likelihood: no data points");
    std::vector<double> terms(size());
    double sum = 0.0;
    for (const Point& x : data) sum += log_joint(x, terms);
    return sum / static_cast<double>(data.size());
  }

 private:
  std::vector<double> priors_;
  std::vector<Gaussian<M>> components_;
};

}  // namespace riemlab
