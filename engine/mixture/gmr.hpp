// Gaussian Mixture Regression on a product manifold (paper Sec. III-C, eqs. 19-25).
//
// Given a GMM on P = M_1 x ... x M_K and the input factors (the rest is the output), GMR
// approximates P(x_O | x_I) by one Gaussian N(mu_O, Sigma_O):
//   h_i      proportional to pi_i N(x_I; mu_i,I, Sigma_i,II) (eq. 21 with the priors,
//            docs/conventions.md), computed in log space and normalised by log-sum-exp (no 0/0
//            far from every component);
//   mu_i^O|I the conditional mean of component i (eqs. 16-18, the engine's Conditioner);
//   mu_O     the weighted mean of the mu_i^O|I, iterated: Delta = sum_i h_i Log_mu_O(mu_i^O|I),
//            mu_O <- Exp_mu_O(Delta) (22-23), from the conditional mean of the most responsible
//            component (the reference library starts from component 0's, so it may take more
//            iterations to the same point), until |Delta| is below the tolerance;
//   Sigma_O  = sum_i h_i R_i Sigma_i,O|I R_i^T, R_i = transport mu_i^O|I -> mu_O (24-25).
// A Gmr is prepared once from a GMM (marginals and conditioners) and then answers one query or a
// batch of them; predict() with a reused Workspace and Prediction answers without allocating (a
// controller's loop).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "engine/gaussian/condition.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

struct GmrOptions {
  ConditionOptions condition{};  // each component's conditioning (16-18)
  GaussNewtonOptions mean{};     // the iterated weighted mean (22-23)
  // A component with 0 < h_i < marginal_below contributes its output marginal N(mu_i,O,
  // Sigma_i,OO) in place of its conditional, saving the conditioning. The default, 1e-12, keeps
  // the answer exact to the loop's tolerance (such a component moves the mean by less than 1e-12
  // of a distance) and spares the conditioning of components far from the input, whose
  // regression can reach beyond the output's injectivity radius (pi/2 on S^3) and not converge.
  // 0 conditions every component with h_i > 0. The reference library uses 1e-5 (its "tight" GMR
  // numbers in statistics.json are reproduced to 1e-10 only with it).
  double marginal_below = 1e-12;
};

template <class Out>
struct GmrResult {
  Gaussian<Out> gaussian;                // N(mu_O, Sigma_O)
  std::vector<double> responsibilities;  // h_i, summing to 1
  ConvergenceReport mean_report;         // the loop of (22-23)
};

template <class P, std::size_t... In>
class Gmr;

template <>
class Gmr<Manifold> {
 public:
  // Throws DimensionError for a bad split (FactorSplit), Error for bad options.
  Gmr(const Gmm<Manifold>& gmm, std::span<const int> input_factors,
      const GmrOptions& options = {});

  std::size_t size() const { return priors_.size(); }
  const FactorSplit& split() const { return conditioners_.front().split(); }
  const Manifold& input() const { return split().input(); }
  const Manifold& output() const { return split().output(); }

  // h_i(x_I), eq. (21) with the priors, by log-sum-exp.
  std::vector<double> responsibilities(ConstVectorRef x_in) const;

  // P(x_O | x_I) ~ N(mu_O, Sigma_O), eqs. (19)-(25).
  GmrResult<Manifold> operator()(ConstVectorRef x_in) const;

  // Many queries at once (the columns of inputs, a time-driven trajectory): one result each.
  std::vector<GmrResult<Manifold>> batch(ConstMatrixRef inputs) const;

  // One answer as plain arrays: what operator() returns before it is made a Gaussian.
  struct Prediction {
    Eigen::VectorXd mean;                  // a point of the output
    Eigen::MatrixXd covariance;            // Sigma_O in the tangent space at the mean
    std::vector<double> responsibilities;  // h_i
    ConvergenceReport report;              // the loop of (22-23)
  };
  // Buffers of one query, sized at the first and reused by the next.
  struct Workspace {
    Conditioner<Manifold>::Workspace condition;
    std::vector<Conditional> conditionals;
    std::vector<char> contributes;
    Eigen::VectorXd v, delta, next;
    Eigen::MatrixXd r, scratch, sigma;
  };
  // The same as operator() into `out`: with `work` and `out` reused from the previous query, no
  // allocation (bench/: BM_GmrPerTick).
  void predict(ConstVectorRef x_in, Prediction& out, Workspace& work) const;

 private:
  void log_responsibilities(ConstVectorRef x_in, std::vector<double>& h) const;

  std::vector<double> priors_;
  GmrOptions options_;
  std::vector<Gaussian<Manifold>> input_marginals_;
  std::vector<Gaussian<Manifold>> output_marginals_;
  std::vector<Conditioner<Manifold>> conditioners_;
};

}  // namespace riemlab
