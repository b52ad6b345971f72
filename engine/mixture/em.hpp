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

#include <functional>
#include <string>
#include <vector>

#include "engine/gaussian/covariance.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

inline constexpr double kLikelihoodRoundoff = 1e-12;

struct EmOptions {
  double tolerance = 1e-5;  // on |L_s - L_{s-1}|, the change of the average log-likelihood
  int max_steps = 100;      // M steps cap
  int min_steps = 5;        // no convergence test before step min_steps + 1
  Regularization regularization = Regularization::shrinkage(1e-3);
  GaussNewtonOptions mle{};           // the Gauss-Newton of every M step's weighted MLE
  double min_component_weight = 1e-6;  // in points: below it a component has lost its data
  // Called after every E step with the step s (0: the initial model) and L_s: progress for a
  // user watching a long fit (riemlab fit prints it). Empty: nothing is called.
  std::function<void(int step, double average_log_likelihood)> on_step;
};

enum class EmStop { Converged, StepCap, LikelihoodDecreased };

struct EmReport {
  std::vector<double> average_log_likelihood;  // L_0 (initial model) ... L of the returned model
  int steps = 0;                               // M steps in the returned model
  EmStop stop = EmStop::StepCap;
  double rejected_decrease = 0.0;  // L_{s-1} - L_s of a rejected step (0 if none)

  bool converged() const { return stop == EmStop::Converged; }
  std::string to_string() const;
};

template <class M>
struct EmFit {
  Gmm<M> gmm;
  EmReport report;
};

// EM from `initial` on the columns of data. Throws DataError (no data, fewer points than
// components, a component that lost its data, a point of zero likelihood), DimensionError,
// DomainError (a point off the manifold), CovarianceError (a singular M step).
EmFit<Manifold> fit_em(ConstMatrixRef data, const Gmm<Manifold>& initial,
                       const EmOptions& options = {});

}  // namespace riemlab
