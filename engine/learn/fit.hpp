// Fitting a GMM to demonstrations (Sec. III-C), choosing its number of components by BIC, and
// the task-parameterized fit of Sec. III-D: what `riemlab fit` runs.
//
// For each K in [k_min, k_max]: the initial model (time-based: K equal bins of the time factor,
// which must be R1; or k-means++ from `seed`), then EM (mixture/em.hpp). The model kept is the
// one of lowest BIC = -2 N L + p ln N, with N the samples, L their average log-likelihood and
// p = (K - 1) + K (d + d (d + 1) / 2) the free parameters (d the manifold's dimension).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/learn/demonstrations.hpp"
#include "engine/mixture/em.hpp"
#include "engine/mixture/task_parameters.hpp"

namespace riemlab::learn {

enum class Init { Time, KMeans };

struct FitOptions {
  int k_min = 3, k_max = 3;
  Init init = Init::Time;
  int time_factor = 0;      // the R1 factor the time-based initialisation bins
  std::uint64_t seed = 1;   // k-means++'s draws
  EmOptions em{};
};

struct KScore {
  int k = 0;
  double average_log_likelihood = 0.0;
  double bic = 0.0;
  EmReport report;
};

struct FitResult {
  Gmm<Manifold> gmm;
  EmReport report;            // the kept fit's
  std::vector<KScore> scores; // every K, in order
};

// Called as the fits progress: (K, EM step, average log-likelihood).
using FitProgress = std::function<void(int k, int step, double average_log_likelihood)>;

// The number of free parameters of a K-component GMM on a manifold of dimension d.
long long free_parameters(int k, int d);
double bic(double average_log_likelihood, Eigen::Index samples, int k, int d);

// Throws DataError (fewer samples than K, no time factor for --init time, ...), Error for bad
// options, and EM's errors (each naming the K it failed at).
FitResult fit_gmm(const Manifold& m, ConstMatrixRef points, const FitOptions& options,
                  const FitProgress& progress = {});

// The frames of every demonstration (docs/data-format.md, "Frames"): frames[d][j] are the task
// parameters of frame j of demonstration d.
using DemonstrationFrames = std::vector<std::vector<TaskParameters<Manifold>>>;

// Frame j's local data: every demonstration's samples moved to its frame j (Sec. III-D,
// the inverse of eq. 26).
Eigen::MatrixXd local_points(const DemonstrationSet& demos, const DemonstrationFrames& frames,
                             std::size_t frame);

// One GMM per frame, each fitted to its frame's local data with the same options.
std::vector<FitResult> fit_tpgmm(const DemonstrationSet& demos, const DemonstrationFrames& frames,
                                 const FitOptions& options, const FitProgress& progress = {});

}  // namespace riemlab::learn
