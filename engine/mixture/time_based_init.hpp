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
#include <type_traits>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/mle.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

enum class TimeBins { Closed, ReferenceHalfOpen };

template <Manifold M>
struct TimeBasedOptions {
  Regularization regularization = Regularization::shrinkage(1e-3);
  TimeBins bins = TimeBins::Closed;
  GaussNewtonOptions mean{};  // the Gauss-Newton of each bin's MLE
  // Where each bin's MLE starts; default: the bin's first point. (The reference library starts
  // at the origin e with |Delta| < 1e-4: with both, em_R1xS2.after_init_time_based is
  // reproduced to 1e-15.)
  std::optional<typename M::Point> initial_mean;
};

// The time-based GMM of `data` with the times `t` given separately (one per point).
template <Manifold M>
Gmm<M> init_time_based(std::span<const typename M::Point> data, std::span<const double> t, int k,
                       const TimeBasedOptions<M>& options = {}) {
  constexpr const char* op = "init_time_based";
  if (k < 1) throw DataError(std::string(op) + ": the number of components must be >= 1 (got " +
                             std::to_string(k) + ")");
  if (data.empty()) throw DataError(std::string(op) + ": no data points");
  if (t.size() != data.size())
    throw DimensionError(std::string(op) + ": " + std::to_string(t.size()) + " times for " +
                         std::to_string(data.size()) + " points");
  if (data.size() < static_cast<std::size_t>(k))
    throw DataError(std::string(op) + ": " + std::to_string(data.size()) + " points for " +
                    std::to_string(k) + " components (need at least one point per component)");
  double t_min = t[0], t_max = t[0];
  for (std::size_t n = 0; n < t.size(); ++n) {
    if (!std::isfinite(t[n]))
      throw DataError(std::string(op) + ": time " + std::to_string(n) + " is " + format(t[n]));
    t_min = std::min(t_min, t[n]);
    t_max = std::max(t_max, t[n]);
  }
  if (!(t_max > t_min))
    throw DataError(std::string(op) + ": every point has the same time " + format(t_min) +
                    "; there is nothing to split into " + std::to_string(k) + " bins");

  const double width = (t_max - t_min) / k;
  std::vector<double> priors(k, 1.0 / k);
  std::vector<Gaussian<M>> components;
  for (int c = 0; c < k; ++c) {
    const double lo = t_min + c * width;
    const double hi = c + 1 == k ? t_max : t_min + (c + 1) * width;
    const bool closed = c + 1 == k && options.bins == TimeBins::Closed;
    std::vector<double> w(data.size(), 0.0);
    int count = 0;
    for (std::size_t n = 0; n < data.size(); ++n)
      if (t[n] >= lo && (t[n] < hi || (closed && t[n] == hi))) w[n] = 1.0, ++count;
    if (count == 0)
      throw DataError(std::string(op) + ": no point has its time in bin " + std::to_string(c) +
                      " [" + format(lo) + ", " + format(hi) + ")");
    try {
      components.push_back(
          mle<M>(data, w, MleOptions<M>{options.mean, options.regularization, options.initial_mean})
              .gaussian);
    } catch (const CovarianceError& e) {
      throw CovarianceError(std::string(op) + ": component " + std::to_string(c) + " (" +
                            std::to_string(count) + " points with t in [" + format(lo) + ", " +
                            format(hi) + ")): " + e.what());
    }
  }
  return Gmm<M>(std::move(priors), std::move(components));
}

// The time-based GMM on a product whose factor T (an R1) is the time.
template <std::size_t T, class P>
Gmm<P> init_time_based(std::span<const typename P::Point> data, int k,
                       const TimeBasedOptions<P>& options = {}) {
  static_assert(std::is_same_v<typename P::template Factor<T>, R1>,
                "init_time_based<T>: factor T of the product must be R1 (the time)");
  std::vector<double> t(data.size());
  for (std::size_t n = 0; n < data.size(); ++n) t[n] = data[n][P::kPointOffset[T]];
  return init_time_based<P>(data, std::span<const double>(t), k, options);
}

}  // namespace riemlab

#include "engine/instantiations/time_based_init_extern.hpp"
