// Fitting GMMs to demonstrations, by BIC over a range of K (fit.hpp).
#include "engine/learn/fit.hpp"

#include <cmath>
#include <random>
#include <string>

#include "engine/errors.hpp"
#include "engine/mixture/kmeans.hpp"
#include "engine/mixture/time_based_init.hpp"

namespace riemlab::learn {
namespace {

void check_options(const Manifold& m, Eigen::Index samples, const FitOptions& o) {
  if (o.k_min < 1 || o.k_max < o.k_min || o.k_max > 1000)
    throw Error("fit: the components must be a K or a range KMIN:KMAX with 1 <= KMIN <= KMAX "
                "<= 1000 (got " + std::to_string(o.k_min) + ":" + std::to_string(o.k_max) + ")");
  if (samples < o.k_max)
    throw DataError("fit: " + std::to_string(samples) + " samples for " +
                    std::to_string(o.k_max) + " components (need at least one per component)");
  if (o.init == Init::Time) {
    if (o.time_factor < 0 || o.time_factor >= m.factor_count() ||
        !m.factor(o.time_factor).euclidean() || m.factor(o.time_factor).dim() != 1)
      throw DataError("fit: the time-based initialisation bins an R1 factor (the time); factor " +
                      std::to_string(o.time_factor) + " of " + m.key() + " is " +
                      (o.time_factor >= 0 && o.time_factor < m.factor_count()
                           ? m.factor(o.time_factor).name()
                           : std::string("missing")) +
                      " (use --init kmeans++)");
  }
}

Gmm<Manifold> initial_model(const Manifold& m, ConstMatrixRef points, int k,
                            const FitOptions& o) {
  if (o.init == Init::Time) {
    TimeBasedOptions<Manifold> init{o.em.regularization, TimeBins::Closed, o.em.mle, {}};
    return init_time_based(m, points, o.time_factor, k, init);
  }
  std::mt19937_64 rng(o.seed);
  KMeansOptions kmeans;
  kmeans.mean = o.em.mle;
  return init_kmeans(m, points, k, rng, o.em.regularization, kmeans);
}

}  // namespace

long long free_parameters(int k, int d) {
  return (k - 1) + static_cast<long long>(k) * (d + static_cast<long long>(d) * (d + 1) / 2);
}

double bic(double average_log_likelihood, Eigen::Index samples, int k, int d) {
  const double n = static_cast<double>(samples);
  return -2.0 * n * average_log_likelihood +
         static_cast<double>(free_parameters(k, d)) * std::log(n);
}

FitResult fit_gmm(const Manifold& m, ConstMatrixRef points, const FitOptions& options,
                  const FitProgress& progress) {
  check_options(m, points.cols(), options);
  std::optional<FitResult> best;
  std::vector<KScore> scores;
  for (int k = options.k_min; k <= options.k_max; ++k) {
    EmOptions em = options.em;
    if (progress) em.on_step = [&](int step, double l) { progress(k, step, l); };
    try {
      EmFit<Manifold> fit = fit_em(points, initial_model(m, points, k, options), em);
      const double l = fit.report.average_log_likelihood.back();
      scores.push_back({k, l, bic(l, points.cols(), k, m.dim()), fit.report});
      if (!best || scores.back().bic < bic(best->report.average_log_likelihood.back(),
                                           points.cols(), static_cast<int>(best->gmm.size()),
                                           m.dim()))
        best = FitResult{std::move(fit.gmm), fit.report, {}};
    } catch (const Error&) {
      rethrow_with_prefix("fit with K = " + std::to_string(k) + ": ");
    }
  }
  best->scores = std::move(scores);
  return std::move(*best);
}

Eigen::MatrixXd local_points(const DemonstrationSet& demos, const DemonstrationFrames& frames,
                             std::size_t frame) {
  if (frames.size() != demos.demos.size())
    throw DimensionError("frames for " + std::to_string(frames.size()) + " demonstrations, " +
                         std::to_string(demos.demos.size()) + " in the data");
  Eigen::MatrixXd out(demos.manifold.ambient_dim(), demos.samples());
  Eigen::Index at = 0;
  for (std::size_t d = 0; d < demos.demos.size(); ++d) {
    if (frame >= frames[d].size())
      throw DimensionError("demonstration '" + demos.demos[d].label + "' has " +
                           std::to_string(frames[d].size()) + " frames, not " +
                           std::to_string(frame + 1));
    const Eigen::MatrixXd& x = demos.demos[d].points;
    for (Eigen::Index i = 0; i < x.cols(); ++i) out.col(at++) = frames[d][frame].to_local(x.col(i));
  }
  return out;
}

std::vector<FitResult> fit_tpgmm(const DemonstrationSet& demos, const DemonstrationFrames& frames,
                                 const FitOptions& options, const FitProgress& progress) {
  if (frames.empty() || frames.front().empty())
    throw DataError("fit: a task-parameterized model needs at least one frame per demonstration");
  std::vector<FitResult> out;
  for (std::size_t j = 0; j < frames.front().size(); ++j) {
    try {
      out.push_back(fit_gmm(demos.manifold, local_points(demos, frames, j), options, progress));
    } catch (const Error&) {
      rethrow_with_prefix("frame " + std::to_string(j) + ": ");
    }
  }
  return out;
}

}  // namespace riemlab::learn
