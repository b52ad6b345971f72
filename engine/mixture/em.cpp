// Expectation-Maximisation for a GMM on a run-time manifold (em.hpp).
#include "engine/mixture/em.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "engine/gaussian/mle.hpp"
#include "engine/linalg/scratch.hpp"

namespace riemlab {
namespace {

// E step: gamma(k, n) and the average log-likelihood, in log space:
// log(pi_k N_k(x_n)) = log pi_k + log_normalizer_k - 1/2 Log_mu_k(x_n)^T Sigma_k^-1 Log_mu_k(x_n).
double expectation(const Gmm<Manifold>& gmm, const Eigen::MatrixXd& x, Eigen::MatrixXd& logs,
                   Eigen::MatrixXd& gamma) {
  const std::size_t k = gmm.size();
  const Eigen::Index n_points = x.cols();
  gamma.resize(static_cast<Eigen::Index>(k), n_points);
  for (std::size_t c = 0; c < k; ++c) {  // gamma holds log(pi_k N_k(x_n)) first
    const Gaussian<Manifold>& g = gmm.component(c);
    MapsAt<Manifold>(g.manifold(), g.mean()).log_columns(x, logs, false, "EM");
    const double constant = std::log(gmm.prior(c)) + g.log_normalizer();
    for (Eigen::Index n = 0; n < n_points; ++n)
      gamma(c, n) = constant - 0.5 * quadratic_form(g.precision(), &logs(0, n));
  }
  std::vector<double> terms(k);
  double sum = 0.0;
  for (Eigen::Index n = 0; n < n_points; ++n) {
    for (std::size_t c = 0; c < k; ++c) terms[c] = gamma(c, n);
    const double total = detail::log_sum_exp(terms);
    if (!std::isfinite(total))
      throw DataError("EM: data point " + std::to_string(n) + " " + format(x.col(n)) +
                      " has log-likelihood " + format(total) + " under every component");
    sum += total;
    for (std::size_t c = 0; c < k; ++c) gamma(c, n) = std::exp(terms[c] - total);
  }
  return sum / static_cast<double>(n_points);
}

// M step: new priors and weighted MLEs (Table II row 1), each started at the component's
// current mean.
Gmm<Manifold> maximization(const Gmm<Manifold>& gmm, const Eigen::MatrixXd& x,
                           const Eigen::MatrixXd& gamma, const EmOptions& options, int step) {
  std::vector<double> priors;
  std::vector<Gaussian<Manifold>> components;
  std::vector<double> h(x.cols());
  for (std::size_t c = 0; c < gmm.size(); ++c) {
    double weight = 0.0;
    for (Eigen::Index n = 0; n < x.cols(); ++n) weight += gamma(c, n);
    if (!(weight >= options.min_component_weight))
      throw DataError("EM step " + std::to_string(step) + ": component " + std::to_string(c) +
                      " has lost its data (total responsibility " + format(weight) +
                      " points, below " + format(options.min_component_weight) +
                      "); use fewer components or another initialisation");
    priors.push_back(weight / static_cast<double>(x.cols()));
    for (Eigen::Index n = 0; n < x.cols(); ++n) h[n] = gamma(c, n) / weight;
    try {
      components.push_back(detail::weighted_mle(gmm.manifold(), x, h, gmm.component(c).mean(),
                                                options.mle, options.regularization,
                                                "EM M step (mle)")
                               .gaussian);
    } catch (const CovarianceError& e) {
      throw CovarianceError("EM step " + std::to_string(step) + ", component " +
                            std::to_string(c) + " (total responsibility " + format(weight) +
                            " points): the estimated covariance is singular (degenerate data; "
                            "use a regularization). " + e.what());
    }
  }
  return Gmm<Manifold>(std::move(priors), std::move(components));
}

}  // namespace

std::string EmReport::to_string() const {
  const char* why = stop == EmStop::Converged ? "converged"
                    : stop == EmStop::StepCap ? "reached the step cap"
                                              : "stopped at its best model (the next step "
                                                "decreased the likelihood)";
  return std::string("EM ") + why + " after " + std::to_string(steps) +
         " steps, average log-likelihood " +
         (average_log_likelihood.empty() ? std::string("?") : format(average_log_likelihood.back()));
}

EmFit<Manifold> fit_em(ConstMatrixRef data, const Gmm<Manifold>& initial,
                       const EmOptions& options) {
  if (data.cols() == 0) throw DataError("EM: no data points");
  if (static_cast<std::size_t>(data.cols()) < initial.size())
    throw DataError("EM: " + std::to_string(data.cols()) + " data points for " +
                    std::to_string(initial.size()) + " components");
  if (!(options.tolerance >= 0.0) || options.max_steps < 0 || options.min_steps < 0 ||
      !(options.min_component_weight > 0.0))
    throw Error("EM: needs tolerance >= 0, max_steps >= 0, min_steps >= 0 and "
                "min_component_weight > 0 (got " + format(options.tolerance) + ", " +
                std::to_string(options.max_steps) + ", " + std::to_string(options.min_steps) +
                ", " + format(options.min_component_weight) + ")");
  const Manifold& m = initial.manifold();
  m.check_point_size(data.rows(), "EM: data points");
  Eigen::MatrixXd x(data.rows(), data.cols());
  for (Eigen::Index n = 0; n < data.cols(); ++n) {
    m.check_point(data.col(n), "EM: data point " + std::to_string(n));
    m.project(data.col(n), x.col(n));
  }

  EmFit<Manifold> fit{initial, {}};
  EmReport& report = fit.report;
  Eigen::MatrixXd logs(m.dim(), x.cols()), gamma;
  std::optional<Gmm<Manifold>> before;  // theta_{s-1}, to return if step s is rejected
  for (int s = 0;; ++s) {
    const double l = expectation(fit.gmm, x, logs, gamma);
    if (options.on_step) options.on_step(s, l);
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
    if (s > options.min_steps &&
        std::abs(l - report.average_log_likelihood[s - 1]) < options.tolerance) {
      report.stop = EmStop::Converged;
      return fit;
    }
    if (s == options.max_steps) {
      report.stop = EmStop::StepCap;
      return fit;
    }
    before = fit.gmm;
    fit.gmm = maximization(fit.gmm, x, gamma, options, s + 1);
  }
}

}  // namespace riemlab
