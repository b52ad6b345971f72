// A Gaussian mixture model on a Riemannian manifold (paper Sec. III-C, the equation before (19)):
//   P(x) = sum_i pi_i N_M(x; mu_i, Sigma_i),   pi_i >= 0,   sum_i pi_i = 1,
// each component a Riemannian Gaussian (6) with its covariance in the tangent space at its mean.
// Densities are combined in log space (log-sum-exp), so that a point far from every component
// gets a very negative log-density and well-defined responsibilities, never 0/0.
#pragma once

#include <span>
#include <vector>

#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

// The priors must sum to 1 within this tolerance; they are then renormalised exactly.
inline constexpr double kPriorSumTolerance = 1e-6;

namespace detail {
// log(sum_k exp(a_k)), exact for values of any magnitude; -inf when every a_k is -inf.
double log_sum_exp(std::span<const double> a);
}  // namespace detail

template <class M>
class Gmm;

template <>
class Gmm<Manifold> {
 public:
  using Point = Eigen::VectorXd;

  // Validates: at least one component, all on one manifold, one prior per component, priors
  // finite and >= 0 summing to 1 (within kPriorSumTolerance). Throws DataError or DimensionError
  // naming the problem.
  Gmm(std::vector<double> priors, std::vector<Gaussian<Manifold>> components);

  const Manifold& manifold() const { return components_.front().manifold(); }
  std::size_t size() const { return components_.size(); }
  const std::vector<double>& priors() const { return priors_; }
  double prior(std::size_t k) const { return priors_.at(k); }
  const std::vector<Gaussian<Manifold>>& components() const { return components_; }
  const Gaussian<Manifold>& component(std::size_t k) const { return components_.at(k); }

  // log(pi_k N(x; mu_k, Sigma_k)) for every k into `out` (size K); returns their log-sum-exp,
  // log P(x). A zero prior gives -inf for its component and no NaN.
  double log_joint(ConstVectorRef x, std::span<double> out) const;

  // log P(x), eq. before (19), computed by log-sum-exp.
  double log_density(ConstVectorRef x) const;
  double density(ConstVectorRef x) const;

  // The posterior probability of every component given x: pi_k N_k(x) / P(x). They sum to 1.
  std::vector<double> responsibilities(ConstVectorRef x) const;

  // The average log-likelihood (1/N) sum_n log P(x_n) of the columns of data. DataError if empty.
  double average_log_likelihood(ConstMatrixRef data) const;

 private:
  std::vector<double> priors_;
  std::vector<Gaussian<Manifold>> components_;
};

}  // namespace riemlab
