// Gaussian mixture regression, eqs. (19)-(25) (gmr.hpp).
#include "engine/mixture/gmr.hpp"

#include <cmath>
#include <string>

namespace riemlab {
namespace {

std::vector<int> output_factors(const Gmm<Manifold>& gmm, std::span<const int> inputs) {
  return FactorSplit(gmm.manifold(), inputs).output_factors();
}

}  // namespace

Gmr<Manifold>::Gmr(const Gmm<Manifold>& gmm, std::span<const int> input_factors,
                   const GmrOptions& options)
    : priors_(gmm.priors()), options_(options) {
  detail::check_options(options.mean, "GMR weighted mean");
  if (!(options.marginal_below >= 0.0 && options.marginal_below < 1.0))
    throw Error("GMR: marginal_below must be in [0, 1) (got " + format(options.marginal_below) +
                ")");
  const std::vector<int> outputs = output_factors(gmm, input_factors);
  for (const Gaussian<Manifold>& g : gmm.components()) {
    input_marginals_.push_back(marginal(g, input_factors));
    output_marginals_.push_back(marginal(g, outputs));
    conditioners_.emplace_back(g, input_factors, options.condition);
  }
}

void Gmr<Manifold>::log_responsibilities(ConstVectorRef x_in, std::vector<double>& h) const {
  const Manifold& in = input();
  if (x_in.size() != in.ambient_dim()) in.check_point_size(x_in.size(), "GMR: input x_I");
  in.check_point(x_in, "GMR: input x_I");
  h.resize(size());
  for (std::size_t i = 0; i < size(); ++i)
    h[i] = std::log(priors_[i]) + input_marginals_[i].log_density(x_in);
  const double total = detail::log_sum_exp(h);
  if (!std::isfinite(total))
    throw DataError("GMR: the input " + format(x_in) + " has zero likelihood under every "
                    "component (log-likelihood " + format(total) + ")");
  for (double& v : h) v = std::exp(v - total);
}

std::vector<double> Gmr<Manifold>::responsibilities(ConstVectorRef x_in) const {
  std::vector<double> h;
  log_responsibilities(x_in, h);
  return h;
}

void Gmr<Manifold>::predict(ConstVectorRef x_in, Prediction& out, Workspace& work) const {
  constexpr std::string_view op = "GMR weighted mean";
  const Manifold& o = output();
  std::vector<double>& h = out.responsibilities;
  log_responsibilities(x_in, h);

  // The components' conditionals (each mean projected onto the output, as a Gaussian's is); a
  // component with h_i == 0 (underflow) does not contribute.
  work.conditionals.resize(size());
  work.contributes.assign(size(), 0);
  std::size_t top = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (h[i] > h[top]) top = i;
    Conditional& c = work.conditionals[i];
    if (h[i] >= options_.marginal_below && h[i] > 0.0) {
      try {
        conditioners_[i].condition(x_in, nullptr, work.condition, c);
      } catch (const ConvergenceError&) {
        rethrow_with_prefix("GMR: component " + std::to_string(i) + " (responsibility " +
                            format(h[i]) + "): ");
      }
      o.project(c.mean, c.mean);
      work.contributes[i] = 1;
    } else if (h[i] > 0.0) {
      c.mean = output_marginals_[i].mean();
      c.covariance = output_marginals_[i].covariance();
      work.contributes[i] = 1;
    }
  }

  // Iterated weighted mean (22)-(23).
  out.mean = work.conditionals[top].mean;
  work.v.resize(o.dim());
  work.delta.resize(o.dim());
  work.next.resize(o.ambient_dim());
  out.report.reset();
  for (;;) {
    work.delta.setZero();
    for (std::size_t i = 0; i < size(); ++i) {
      if (!work.contributes[i]) continue;
      o.log(out.mean, work.conditionals[i].mean, work.v);
      work.delta += h[i] * work.v;
    }
    o.exp(out.mean, work.delta, work.next);
    out.mean.swap(work.next);
    if (detail::record_step(out.report, work.delta.norm(), options_.mean, op)) break;
  }
  detail::finish(out.report, options_.mean, op);

  // Covariance (24)-(25): the conditionals' covariances transported to mu_O, weighted.
  work.r.resize(o.dim(), o.dim());
  work.sigma.setZero(o.dim(), o.dim());
  for (std::size_t i = 0; i < size(); ++i) {
    if (!work.contributes[i]) continue;
    o.transport(work.conditionals[i].mean, out.mean, work.r);
    work.scratch.noalias() = work.r * work.conditionals[i].covariance;
    work.sigma.noalias() += h[i] * (work.scratch * work.r.transpose());
  }
  out.covariance = 0.5 * (work.sigma + work.sigma.transpose());
}

GmrResult<Manifold> Gmr<Manifold>::operator()(ConstVectorRef x_in) const {
  thread_local Prediction out;  // this thread's buffers of the previous query, reused
  thread_local Workspace work;
  predict(x_in, out, work);
  return {Gaussian<Manifold>(output(), out.mean, out.covariance), out.responsibilities,
          out.report};
}

std::vector<GmrResult<Manifold>> Gmr<Manifold>::batch(ConstMatrixRef inputs) const {
  std::vector<GmrResult<Manifold>> results;
  results.reserve(inputs.cols());
  Prediction out;
  Workspace work;
  for (Eigen::Index j = 0; j < inputs.cols(); ++j) {
    predict(inputs.col(j), out, work);
    results.push_back({Gaussian<Manifold>(output(), out.mean, out.covariance),
                       out.responsibilities, out.report});
  }
  return results;
}

}  // namespace riemlab
