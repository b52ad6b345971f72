// Gaussian Mixture Regression on a product manifold (paper Sec. III-C, eqs. 19-25).
//
// Given a GMM on P = M_1 x ... x M_K and the input factors In... (the rest is the output),
// GMR approximates P(x_O | x_I) by one Gaussian N(mu_O, Sigma_O):
//   h_i      proportional to pi_i N(x_I; mu_i,I, Sigma_i,II) (eq. 21 with the priors, NOTES.md),
//            computed in log space and normalised by log-sum-exp (no 0/0 far from every
//            component);
//   mu_i^O|I the conditional mean of component i (eqs. 16-18, the engine's Conditioner);
//   mu_O     the weighted mean of the mu_i^O|I, iterated: Delta = sum_i h_i Log_mu_O(mu_i^O|I),
//            mu_O <- Exp_mu_O(Delta) (22-23), from the conditional mean of the most responsible
//            component (the reference library starts from component 0's, so it may take more
//            iterations to the same point), until |Delta| is below the tolerance;
//   Sigma_O  = sum_i h_i R_i Sigma_i,O|I R_i^T, R_i = transport mu_i^O|I -> mu_O (24-25).
// A Gmr is prepared once from a GMM (marginals and conditioners) and then answers one query or a
// batch of them.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/condition.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

struct GmrOptions {
  ConditionOptions condition{};  // each component's conditioning (16-18)
  GaussNewtonOptions mean{};     // the iterated weighted mean (22-23)
  // A component with 0 < h_i < marginal_below contributes its output marginal N(mu_i,O,
  // Sigma_i,OO) in place of its conditional, saving the conditioning. 0 (the default) conditions
  // every contributing component: exact. The reference library does this with 1e-5 (its "tight"
  // GMR numbers in statistics.json are reproduced to 1e-10 only with it).
  double marginal_below = 0.0;
};

namespace detail {
template <class P, std::size_t... Out>
auto output_marginal(const Gaussian<P>& g, std::index_sequence<Out...>) {
  return marginal<Out...>(g);
}
}  // namespace detail

template <Manifold Out>
struct GmrResult {
  Gaussian<Out> gaussian;                // N(mu_O, Sigma_O)
  std::vector<double> responsibilities;  // h_i, summing to 1
  ConvergenceReport mean_report;         // the loop of (22-23)
};

template <class P, std::size_t... In>
class Gmr {
 public:
  using ComponentConditioner = Conditioner<P, In...>;
  using Input = typename ComponentConditioner::Input;
  using Output = typename ComponentConditioner::Output;
  using InputPoint = typename Input::Point;
  using OutputPoint = typename Output::Point;

  explicit Gmr(const Gmm<P>& gmm, const GmrOptions& options = {});

  std::size_t size() const { return priors_.size(); }

  // h_i(x_I), eq. (21) with the priors, by log-sum-exp.
  std::vector<double> responsibilities(const InputPoint& x_in) const;

  // P(x_O | x_I) ~ N(mu_O, Sigma_O), eqs. (19)-(25).
  GmrResult<Output> operator()(const InputPoint& x_in) const;

  // Many queries at once (a time-driven trajectory): one result per input, in order.
  std::vector<GmrResult<Output>> operator()(std::span<const InputPoint> inputs) const {
    std::vector<GmrResult<Output>> out;
    out.reserve(inputs.size());
    for (const InputPoint& x : inputs) out.push_back((*this)(x));
    return out;
  }
  std::vector<GmrResult<Output>> operator()(const std::vector<InputPoint>& inputs) const {
    return (*this)(std::span<const InputPoint>(inputs));
  }

 private:
  std::vector<double> priors_;
  GmrOptions options_;
  std::vector<Gaussian<Input>> input_marginals_;
  std::vector<Gaussian<Output>> output_marginals_;
  std::vector<ComponentConditioner> conditioners_;
};

// Outside the class, so that they are not inline: for the products declared in
// engine/instantiations/gmr_extern.hpp they are compiled once, there.
template <class P, std::size_t... In>
Gmr<P, In...>::Gmr(const Gmm<P>& gmm, const GmrOptions& options)
    : priors_(gmm.priors()), options_(options) {
  detail::check_options(options.mean, "GMR weighted mean");
  if (!(options.marginal_below >= 0.0 && options.marginal_below < 1.0))
    throw Error("GMR: marginal_below must be in [0, 1) (got " + format(options.marginal_below) + ")");
  for (const Gaussian<P>& g : gmm.components()) {
    input_marginals_.push_back(marginal<In...>(g));
    output_marginals_.push_back(detail::output_marginal<P>(g, ComplementFactors<P, In...>{}));
    conditioners_.emplace_back(g, options.condition);
  }
}

template <class P, std::size_t... In>
std::vector<double> Gmr<P, In...>::responsibilities(const InputPoint& x_in) const {
  Input::check_point(x_in, "GMR: input x_I");
  std::vector<double> h(size());
  for (std::size_t i = 0; i < size(); ++i)
    h[i] = std::log(priors_[i]) + input_marginals_[i].log_density(x_in);
  const double total = detail::log_sum_exp(h);
  if (!std::isfinite(total))
    throw DataError("GMR: the input " + format(x_in) + " has zero likelihood under every "
                    "component (log-likelihood " + format(total) + ")");
  for (double& v : h) v = std::exp(v - total);
  return h;
}

template <class P, std::size_t... In>
auto Gmr<P, In...>::operator()(const InputPoint& x_in) const -> GmrResult<Output> {
  using OutTangent = typename Output::Tangent;
  using OutMatrix = typename Output::Matrix;
  constexpr std::string_view op = "GMR weighted mean";
  std::vector<double> h = responsibilities(x_in);

  // The components' conditionals; a component with h_i == 0 (underflow) does not contribute.
  std::vector<std::optional<Gaussian<Output>>> conditional(size());
  std::size_t top = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (h[i] > h[top]) top = i;
    if (h[i] >= options_.marginal_below && h[i] > 0.0)
      conditional[i] = conditioners_[i](x_in).gaussian;
    else if (h[i] > 0.0)
      conditional[i] = output_marginals_[i];
  }

  // Iterated weighted mean (22)-(23).
  OutputPoint mu = conditional[top]->mean();
  ConvergenceReport report;
  for (;;) {
    OutTangent delta = OutTangent::Zero();
    for (std::size_t i = 0; i < size(); ++i)
      if (conditional[i]) delta += h[i] * Output::log(mu, conditional[i]->mean());
    mu = Output::exp(mu, delta);
    if (detail::record_step(report, delta.norm(), options_.mean, op)) break;
  }
  detail::finish(report, options_.mean, op);

  // Covariance (24)-(25): the conditionals' covariances transported to mu_O, weighted.
  OutMatrix sigma = OutMatrix::Zero();
  for (std::size_t i = 0; i < size(); ++i) {
    if (!conditional[i]) continue;
    const OutMatrix r = Output::transport(conditional[i]->mean(), mu);
    sigma += h[i] * r * conditional[i]->covariance() * r.transpose();
  }
  return {Gaussian<Output>(mu, 0.5 * (sigma + sigma.transpose())), std::move(h),
          std::move(report)};
}

}  // namespace riemlab

#include "engine/instantiations/gmr_extern.hpp"
