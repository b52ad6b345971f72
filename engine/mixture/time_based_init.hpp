// Time-based initialisation of a GMM, as in the paper's toy example (Sec. IV): the input variable
// t is split into K bins of equal width over [t_min, t_max], and component k is the (regularised)
// MLE (Table II row 1) of the points whose t falls in bin k. Priors start uniform, 1/K (as in the
// reference library).
//
// Bins: edges e_j = t_min + j (t_max - t_min) / K. Bin k holds e_k <= t < e_{k+1}; with
// TimeBins::Closed (the default) the last bin also holds t = t_max. TimeBins::ReferenceHalfOpen
// keeps every bin half-open, which leaves the points at exactly t_max out of every bin: that is
// the reference library's rule (its numbers in statistics.json, em_R1xS2.after_init_time_based,
// are reproduced only with it), offered for comparison.
#pragma once

#include <optional>
#include <span>

#include "engine/gaussian/covariance.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

enum class TimeBins { Closed, ReferenceHalfOpen };

template <class M>
struct TimeBasedOptions {
  Regularization regularization = Regularization::shrinkage(1e-3);
  TimeBins bins = TimeBins::Closed;
  GaussNewtonOptions mean{};  // the Gauss-Newton of each bin's MLE
  // Where each bin's MLE starts; default: the bin's first point. (The reference library starts
  // at the origin e with |Delta| < 1e-4: with both, em_R1xS2.after_init_time_based is
  // reproduced to 1e-15.)
  std::optional<typename M::Point> initial_mean;
};

// The time-based GMM of the columns of data with the times `t` given separately (one per point).
Gmm<Manifold> init_time_based(const Manifold& m, ConstMatrixRef data, std::span<const double> t,
                              int k, const TimeBasedOptions<Manifold>& options = {});

// The time-based GMM with the times in factor `time_factor` of the manifold, which must be R1.
Gmm<Manifold> init_time_based(const Manifold& m, ConstMatrixRef data, int time_factor, int k,
                              const TimeBasedOptions<Manifold>& options = {});

}  // namespace riemlab
