// The true log-likelihood of Fig. 3's product (eq. 12) at a point and in batches
// (product_likelihood.hpp).
#include "scenes/figures/product_likelihood.hpp"

#include <algorithm>
#include <limits>
#include <list>
#include <utility>

#include "scenes/figures/sphere_drawing.hpp"
#include "engine/errors.hpp"
#include "engine/typed/batch.hpp"
#include "engine/typed/product.hpp"

namespace riemlab::figures::detail {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr int kTrueGridRows = 240;

}  // namespace

// The true log-likelihood, and a very low value at the antipode of a mean (no logarithm there).
double true_log_likelihood(const std::vector<Gaussian<S2>>& gs, const Vec3& x) {
  try {
    return product_log_likelihood<S2>(gs, x);
  } catch (const DomainError&) {
    return -1e30;
  }
}

namespace {

// One Gaussian's log density (eq. 6) at every point by the engine's batch kernel (bit for bit the
// point-by-point values). At a point at the antipode of its mean, where Log_mu is undefined, the
// chunk is evaluated point by point and the point gets -infinity.
std::vector<double> log_density_at(const Gaussian<S2>& g, std::span<const Vec3> points) {
  constexpr double kUndefined = -std::numeric_limits<double>::infinity();
  std::vector<double> term(points.size());
  constexpr std::size_t kChunk = 4096;  // the points redone one by one around a cut locus
  for (std::size_t begin = 0; begin < points.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, points.size() - begin);
    const std::span<const Vec3> chunk(points.data() + begin, n);
    const std::span<double> out(term.data() + begin, n);
    try {
      log_density_many<S2>(g, chunk, out);
    } catch (const DomainError&) {
      for (std::size_t i = 0; i < n; ++i) {
        try {
          out[i] = g.log_density(chunk[i]);
        } catch (const DomainError&) {
          out[i] = kUndefined;
        }
      }
    }
  }
  return term;
}

// The true log-likelihood (eq. 12): the sum of the terms, in the Gaussians' order.
template <class TermOf>
std::vector<double> sum_of_terms(const std::vector<Gaussian<S2>>& gs, std::size_t n, TermOf&& term_of) {
  std::vector<double> sum(n, 0.0);
  for (const Gaussian<S2>& g : gs) {
    const std::vector<double>& term = term_of(g);
    for (std::size_t i = 0; i < n; ++i) sum[i] += term[i];
  }
  return sum;
}

// The terms on the grid or at the samples, the last few kept per thread: the explorer rebuilds
// the figure at every step of a drag, which moves one mean and leaves the other terms as they were.
enum class PointSet { grid, samples };

const std::vector<double>& kept_log_density(const Gaussian<S2>& g, PointSet set) {
  struct Kept {
    PointSet set;
    Vec3 mean;
    Eigen::Matrix2d covariance;
    std::vector<double> values;
  };
  constexpr std::size_t kKept = 6;    // a grid term is 0.9 MB
  thread_local std::list<Kept> kept;  // most recently used first
  for (auto it = kept.begin(); it != kept.end(); ++it) {
    if (it->set == set && it->mean == g.mean() && it->covariance == g.covariance()) {
      kept.splice(kept.begin(), kept, it);
      return kept.front().values;
    }
  }
  std::vector<double> values =
      log_density_at(g, set == PointSet::grid ? true_grid_points() : sample_points());
  if (kept.size() == kKept) kept.pop_back();
  kept.push_front({set, g.mean(), g.covariance(), std::move(values)});
  return kept.front().values;
}

}  // namespace

std::vector<double> true_log_likelihood_many(const std::vector<Gaussian<S2>>& gs,
                                             std::span<const Vec3> points) {
  std::vector<double> term;
  return sum_of_terms(gs, points.size(), [&](const Gaussian<S2>& g) -> const std::vector<double>& {
    term = log_density_at(g, points);
    return term;
  });
}

std::vector<double> true_log_likelihood_at_samples(const std::vector<Gaussian<S2>>& gs) {
  return sum_of_terms(gs, sample_points().size(), [](const Gaussian<S2>& g) -> const std::vector<double>& {
    return kept_log_density(g, PointSet::samples);
  });
}

// The points of the grid and of the samples: the same for every figure, so computed once.
const std::vector<Vec3>& true_grid_points() {
  static const std::vector<Vec3> points = [] {
    std::vector<Vec3> out;
    for (const Eigen::Vector3f& x : SphereGrid::points(kTrueGridRows))
      out.push_back(x.cast<double>().normalized());
    return out;
  }();
  return points;
}
const std::vector<Vec3>& sample_points() {
  static const std::vector<Vec3> points = fibonacci_sphere();
  return points;
}

// The true log-likelihood on the grid, evaluated once for all its contours; a point without a
// value gets true_log_likelihood's -1e30.
SphereGrid true_grid(const std::vector<Gaussian<S2>>& gs) {
  const std::vector<double> sum =
      sum_of_terms(gs, true_grid_points().size(), [](const Gaussian<S2>& g) -> const std::vector<double>& {
        return kept_log_density(g, PointSet::grid);
      });
  std::vector<float> values;
  values.reserve(sum.size());
  for (double v : sum) values.push_back(static_cast<float>(std::max(v, -1e30)));
  return SphereGrid(kTrueGridRows, std::move(values));
}

}  // namespace riemlab::figures::detail
