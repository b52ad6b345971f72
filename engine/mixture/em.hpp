// Expectation-Maximisation for a GMM on a Riemannian manifold (paper Sec. III-C; ref. [10]).
//
// Step s, from the model theta_s:
//   E step   log(pi_k N(x_n; mu_k, Sigma_k)) with the Riemannian Gaussian (6), normalised over k
//            by log-sum-exp into the responsibilities gamma_nk; the average log-likelihood
//            L_s = (1/N) sum_n log P(x_n | theta_s) comes with it.
//   M step   pi_k = (1/N) sum_n gamma_nk, and (mu_k, Sigma_k) the weighted MLE of the data with
//            weights gamma_nk (Table II row 1: Gauss-Newton from the current mu_k), regularised.
// The trace L_0, L_1, ... is kept in the report; L_s is the likelihood of the model theta_s, and
// the last entry is that of the model returned.
//
// Stopping: converged when s > min_steps and |L_s - L_{s-1}| < tolerance; at most max_steps M
// steps. EM cannot decrease L with exact M steps (R^d, no regularisation), but a regularised M
// step (shrinkage especially) or one on a curved manifold (the weighted Karcher mean and scatter
// are not the exact maximiser of (6)) can: measured on the toy example, shrinkage 1e-3 decreases
// L by up to 4e-4 in some steps, no regularisation on R1 x S2 by up to 3e-6. So the loop checks:
// if L_s < L_{s-1}, step s is rejected and theta_{s-1}, the best model met, is returned. The stop
// is Converged if that decrease is below the tolerance after min_steps (the same |L_s - L_{s-1}|
// test) or is round-off (<= kLikelihoodRoundoff (1 + |L|)), else LikelihoodDecreased (a local
// maximum of L along the EM path, not a stationary point). The trace is thus never decreasing.
//
// A component whose total responsibility sum_n gamma_nk falls below min_component_weight (in
// points) has lost its data: EM raises DataError naming the component and the step (use fewer
// components or another initialisation); it never divides by ~0 into a NaN.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/mle.hpp"
#include "engine/mixture/gmm.hpp"
#include "engine/mixture/log_at.hpp"

namespace riemlab {

inline constexpr double kLikelihoodRoundoff = 1e-12;

struct EmOptions {
  double tolerance = 1e-5;  // on |L_s - L_{s-1}|, the change of the average log-likelihood
  int max_steps = 100;      // M steps cap
  int min_steps = 5;        // no convergence test before step min_steps + 1
  Regularization regularization = Regularization::shrinkage(1e-3);
  GaussNewtonOptions mle{};           // the Gauss-Newton of every M step's weighted MLE
  double min_component_weight = 1e-6;  // in points: below it a component has lost its data
};

enum class EmStop { Converged, StepCap, LikelihoodDecreased };

struct EmReport {
  std::vector<double> average_log_likelihood;  // L_0 (initial model) ... L of the returned model
  int steps = 0;                               // M steps in the returned model
  EmStop stop = EmStop::StepCap;
  double rejected_decrease = 0.0;  // L_{s-1} - L_s of a rejected step (0 if none)

  bool converged() const { return stop == EmStop::Converged; }
  std::string to_string() const {
    const char* why = stop == EmStop::Converged ? "converged"
                      : stop == EmStop::StepCap ? "reached the step cap"
                                                : "stopped at its best model (the next step "
                                                  "decreased the likelihood)";
    return std::string("EM ") + why + " after " + std::to_string(steps) +
           " steps, average log-likelihood " +
           (average_log_likelihood.empty() ? std::string("?") : format(average_log_likelihood.back()));
  }
};

template <Manifold M>
struct EmFit {
  Gmm<M> gmm;
  EmReport report;
};

namespace detail {

// E step: gamma[k][n] and the average log-likelihood, in log space:
// log(pi_k N_k(x_n)) = log pi_k + log_normalizer_k - 1/2 Log_mu_k(x_n)^T Sigma_k^-1 Log_mu_k(x_n).
template <Manifold M>
double expectation(const Gmm<M>& gmm, std::span<const typename M::Point> x,
                   std::vector<std::vector<double>>& gamma) {
  const std::size_t k = gmm.size();
  gamma.assign(k, std::vector<double>(x.size()));
  for (std::size_t c = 0; c < k; ++c) {  // gamma holds log(pi_k N_k(x_n)) first
    const Gaussian<M>& g = gmm.component(c);
    const LogAt<M> log_at(g.mean());
    const double constant = std::log(gmm.prior(c)) + g.log_normalizer();
    for (std::size_t n = 0; n < x.size(); ++n) {
      const typename M::Tangent v = log_at(x[n]);
      gamma[c][n] = constant - 0.5 * v.dot(g.precision() * v);
    }
  }
  std::vector<double> terms(k);
  double sum = 0.0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    for (std::size_t c = 0; c < k; ++c) terms[c] = gamma[c][n];
    const double total = log_sum_exp(terms);
    if (!std::isfinite(total))
      throw DataError("EM: data point " + std::to_string(n) + " " + format(x[n]) +
                      " has log-likelihood " + format(total) + " under every component");
    sum += total;
    for (std::size_t c = 0; c < k; ++c) gamma[c][n] = std::exp(terms[c] - total);
  }
  return sum / static_cast<double>(x.size());
}

// The weighted MLE of Table II row 1 (the engine's mle(), same arithmetic), from `start`, with
// each Log_mu prepared once per iteration (LogAt): the M step of one component.
template <Manifold M>
Gaussian<M> weighted_mle(std::span<const typename M::Point> x, std::span<const double> h,
                         typename M::Point mu, const EmOptions& options) {
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;
  ConvergenceReport report;
  for (;;) {
    const LogAt<M> log_at(mu);
    Tangent delta = Tangent::Zero();
    for (std::size_t n = 0; n < x.size(); ++n)
      if (h[n] != 0.0) delta += h[n] * log_at(x[n]);
    mu = M::exp(mu, delta);
    if (record_step(report, delta.norm(), options.mle, "EM M step (mle)")) break;
  }
  finish(report, options.mle, "EM M step (mle)");
  const LogAt<M> log_at(mu);
  Matrix sigma = Matrix::Zero();
  for (std::size_t n = 0; n < x.size(); ++n) {
    if (h[n] == 0.0) continue;
    const Tangent v = log_at(x[n]);
    sigma += h[n] * v * v.transpose();
  }
  return Gaussian<M>(mu, options.regularization.apply(sigma));
}

// M step: new priors and weighted MLEs, each started at the component's current mean.
template <Manifold M>
Gmm<M> maximization(const Gmm<M>& gmm, std::span<const typename M::Point> x,
                    const std::vector<std::vector<double>>& gamma, const EmOptions& options,
                    int step) {
  std::vector<double> priors;
  std::vector<Gaussian<M>> components;
  std::vector<double> h(x.size());
  for (std::size_t c = 0; c < gmm.size(); ++c) {
    double weight = 0.0;
    for (double g : gamma[c]) weight += g;
    if (!(weight >= options.min_component_weight))
      throw DataError("EM step " + std::to_string(step) + ": component " + std::to_string(c) +
                      " has lost its data (total responsibility " + format(weight) +
                      " points, below " + format(options.min_component_weight) +
                      "); use fewer components or another initialisation");
    priors.push_back(weight / static_cast<double>(x.size()));
    for (std::size_t n = 0; n < x.size(); ++n) h[n] = gamma[c][n] / weight;
    try {
      components.push_back(weighted_mle<M>(x, h, gmm.component(c).mean(), options));
    } catch (const CovarianceError& e) {
      throw CovarianceError("EM step " + std::to_string(step) + ", component " +
                            std::to_string(c) + " (total responsibility " + format(weight) +
                            " points): the estimated covariance is singular (degenerate data; "
                            "use a regularization). " + e.what());
    }
  }
  return Gmm<M>(std::move(priors), std::move(components));
}

}  // namespace detail

template <Manifold M>
EmFit<M> fit_em(std::span<const typename M::Point> data, const Gmm<M>& initial,
                const EmOptions& options = {}) {
  using Point = typename M::Point;
  if (data.empty()) throw DataError("EM: no data points");
  if (data.size() < initial.size())
    throw DataError("EM: " + std::to_string(data.size()) + " data points for " +
                    std::to_string(initial.size()) + " components");
  if (!(options.tolerance >= 0.0) || options.max_steps < 0 || options.min_steps < 0 ||
      !(options.min_component_weight > 0.0))
    throw Error("EM: needs tolerance >= 0, max_steps >= 0, min_steps >= 0 and "
                "min_component_weight > 0 (got " + format(options.tolerance) + ", " +
                std::to_string(options.max_steps) + ", " + std::to_string(options.min_steps) +
                ", " + format(options.min_component_weight) + ")");
  std::vector<Point> x(data.size());
  for (std::size_t n = 0; n < data.size(); ++n) {
    M::check_point(data[n], "EM: data point " + std::to_string(n));
    x[n] = M::project(data[n]);
  }

  EmFit<M> fit{initial, {}};
  EmReport& report = fit.report;
  std::vector<std::vector<double>> gamma;
  std::optional<Gmm<M>> before;  // theta_{s-1}, to return if step s is rejected
  for (int s = 0;; ++s) {
    const double l = detail::expectation<M>(fit.gmm, x, gamma);
    if (before) {
      const double l_prev = report.average_log_likelihood.back();
      if (l < l_prev) {  // reject the step: return theta_{s-1}
        fit.gmm = std::move(*before);
        report.rejected_decrease = l_prev - l;
        const bool small = (s > options.min_steps && l_prev - l < options.tolerance) ||
                           l_prev - l <= kLikelihoodRoundoff * (1.0 + std::abs(l));
        report.stop = small ? EmStop::Converged : EmStop::LikelihoodDecreased;
        return fit;
      }
    }
    report.average_log_likelihood.push_back(l);
    report.steps = s;
    if (s > options.min_steps && std::abs(l - report.average_log_likelihood[s - 1]) < options.tolerance) {
      report.stop = EmStop::Converged;
      return fit;
    }
    if (s == options.max_steps) {
      report.stop = EmStop::StepCap;
      return fit;
    }
    before = fit.gmm;
    fit.gmm = detail::maximization<M>(fit.gmm, x, gamma, options, s + 1);
  }
}

template <Manifold M>
EmFit<M> fit_em(const std::vector<typename M::Point>& data, const Gmm<M>& initial,
                const EmOptions& options = {}) {
  return fit_em<M>(std::span<const typename M::Point>(data), initial, options);
}

}  // namespace riemlab

#include "engine/instantiations/em_extern.hpp"
