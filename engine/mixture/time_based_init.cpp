// The time-based initialisation of a GMM (time_based_init.hpp).
#include "engine/mixture/time_based_init.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/gaussian/mle.hpp"

namespace riemlab {

Gmm<Manifold> init_time_based(const Manifold& m, ConstMatrixRef data, std::span<const double> t,
                              int k, const TimeBasedOptions<Manifold>& options) {
  constexpr const char* op = "init_time_based";
  if (k < 1) throw DataError(std::string(op) + ": the number of components must be >= 1 (got " +
                             std::to_string(k) + ")");
  const std::size_t n_points = static_cast<std::size_t>(data.cols());
  if (n_points == 0) throw DataError(std::string(op) + ": no data points");
  if (t.size() != n_points)
    throw DimensionError(std::string(op) + ": " + std::to_string(t.size()) + " times for " +
                         std::to_string(n_points) + " points");
  if (n_points < static_cast<std::size_t>(k))
    throw DataError(std::string(op) + ": " + std::to_string(n_points) + " points for " +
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
  std::vector<Gaussian<Manifold>> components;
  for (int c = 0; c < k; ++c) {
    const double lo = t_min + c * width;
    const double hi = c + 1 == k ? t_max : t_min + (c + 1) * width;
    const bool closed = c + 1 == k && options.bins == TimeBins::Closed;
    std::vector<double> w(n_points, 0.0);
    int count = 0;
    for (std::size_t n = 0; n < n_points; ++n)
      if (t[n] >= lo && (t[n] < hi || (closed && t[n] == hi))) w[n] = 1.0, ++count;
    if (count == 0)
      throw DataError(std::string(op) + ": no point has its time in bin " + std::to_string(c) +
                      " [" + format(lo) + ", " + format(hi) + ")");
    try {
      components.push_back(
          mle(m, data, w,
              MleOptions<Manifold>{options.mean, options.regularization, options.initial_mean})
              .gaussian);
    } catch (const CovarianceError& e) {
      throw CovarianceError(std::string(op) + ": component " + std::to_string(c) + " (" +
                            std::to_string(count) + " points with t in [" + format(lo) + ", " +
                            format(hi) + ")): " + e.what());
    }
  }
  return Gmm<Manifold>(std::move(priors), std::move(components));
}

Gmm<Manifold> init_time_based(const Manifold& m, ConstMatrixRef data, int time_factor, int k,
                              const TimeBasedOptions<Manifold>& options) {
  if (time_factor < 0 || time_factor >= m.factor_count())
    throw DimensionError("init_time_based: " + m.name() + " has no factor " +
                         std::to_string(time_factor));
  if (!m.factor(time_factor).euclidean() || m.factor(time_factor).dim() != 1)
    throw DimensionError("init_time_based: factor " + std::to_string(time_factor) + " of " +
                         m.name() + " is " + m.factor(time_factor).name() +
                         ", not R1 (the time)");
  m.check_point_size(data.rows(), "init_time_based: data points");
  const Eigen::VectorXd t = data.row(m.point_offset(time_factor)).transpose();
  return init_time_based(m, data, std::span<const double>(t.data(), t.size()), k, options);
}

}  // namespace riemlab
