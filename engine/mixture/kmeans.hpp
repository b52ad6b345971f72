// k-means on a manifold with the geodesic distance |Log_x(y)|, seeded by k-means++, and the GMM it
// initialises (an alternative to the time-based initialisation of init.hpp).
//
// Seeding (k-means++): the first centre is a data point drawn uniformly; each next one a data
// point drawn with probability proportional to the squared distance to its nearest centre.
// Lloyd iterations: assign every point to its nearest centre, move every centre to the Karcher
// mean of its points (the mean of Table II row 1, Gauss-Newton), until no label changes. A
// cluster that loses all its points is re-seeded at the point farthest from its own centre
// (documented, deterministic); fewer distinct points than clusters is a DataError.
#pragma once

#include <algorithm>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/gaussian/mle.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

struct KMeansOptions {
  int max_iterations = 100;           // Lloyd iterations cap (reaching it is reported, not thrown)
  GaussNewtonOptions mean{};          // the Karcher mean of each cluster
};

template <Manifold M>
struct KMeansResult {
  std::vector<typename M::Point> centres;
  std::vector<int> labels;  // labels[n] = the cluster of data point n
  int iterations = 0;
  bool converged = false;   // no label changed in the last iteration
};

// The Karcher (Frechet) mean of the points with labels[n] == cluster: Table II row 1 without the
// covariance, started at `start`.
template <Manifold M>
typename M::Point karcher_mean(std::span<const typename M::Point> data, std::span<const int> labels,
                               int cluster, typename M::Point start,
                               const GaussNewtonOptions& options) {
  using Tangent = typename M::Tangent;
  ConvergenceReport report;
  for (;;) {
    Tangent delta = Tangent::Zero();
    int count = 0;
    for (std::size_t n = 0; n < data.size(); ++n)
      if (labels[n] == cluster) {
        delta += M::log(start, data[n]);
        ++count;
      }
    if (count == 0) throw DataError("karcher_mean: cluster " + std::to_string(cluster) + " is empty");
    delta /= static_cast<double>(count);
    start = M::exp(start, delta);
    if (detail::record_step(report, delta.norm(), options, "k-means centre")) break;
  }
  detail::finish(report, options, "k-means centre");
  return start;
}

template <Manifold M, class Rng>
KMeansResult<M> kmeans(std::span<const typename M::Point> data, int k, Rng& rng,
                       const KMeansOptions& options = {}) {
  using Point = typename M::Point;
  if (k < 1) throw DataError("kmeans: the number of clusters must be >= 1 (got " + std::to_string(k) + ")");
  if (data.size() < static_cast<std::size_t>(k))
    throw DataError("kmeans: " + std::to_string(data.size()) + " data points for " +
                    std::to_string(k) + " clusters (need at least one point per cluster)");
  detail::check_options(options.mean, "kmeans");
  std::vector<Point> x(data.size());
  for (std::size_t n = 0; n < data.size(); ++n) {
    M::check_point(data[n], "kmeans: data point " + std::to_string(n));
    x[n] = M::project(data[n]);
  }
  const std::size_t n_points = x.size();

  // k-means++ seeding. d2[n] = squared distance of point n to its nearest centre so far.
  KMeansResult<M> result;
  std::uniform_int_distribution<std::size_t> pick(0, n_points - 1);
  result.centres.push_back(x[pick(rng)]);
  std::vector<double> d2(n_points);
  for (std::size_t n = 0; n < n_points; ++n) {
    const double d = M::distance(result.centres[0], x[n]);
    d2[n] = d * d;
  }
  while (result.centres.size() < static_cast<std::size_t>(k)) {
    double total = 0.0;
    for (double v : d2) total += v;
    if (!(total > 0.0))
      throw DataError("kmeans: the data have fewer than " + std::to_string(k) +
                      " distinct points (all remaining points coincide with the " +
                      std::to_string(result.centres.size()) + " centres chosen so far)");
    std::uniform_real_distribution<double> u(0.0, total);
    const double r = u(rng);
    std::size_t chosen = 0;
    double acc = 0.0;
    for (std::size_t n = 0; n < n_points; ++n) {
      acc += d2[n];
      if (d2[n] > 0.0) chosen = n;  // last candidate with positive mass (guards rounding at the end)
      if (acc >= r && d2[n] > 0.0) break;
    }
    result.centres.push_back(x[chosen]);
    for (std::size_t n = 0; n < n_points; ++n) {
      const double d = M::distance(result.centres.back(), x[n]);
      d2[n] = std::min(d2[n], d * d);
    }
  }

  // Lloyd iterations.
  result.labels.assign(n_points, -1);
  std::vector<double> own(n_points);  // distance of each point to its assigned centre
  while (result.iterations < options.max_iterations) {
    ++result.iterations;
    bool changed = false;
    for (std::size_t n = 0; n < n_points; ++n) {
      int best = 0;
      double best_d = M::distance(result.centres[0], x[n]);
      for (int c = 1; c < k; ++c) {
        const double d = M::distance(result.centres[c], x[n]);
        if (d < best_d) best = c, best_d = d;
      }
      own[n] = best_d;
      if (result.labels[n] != best) result.labels[n] = best, changed = true;
    }
    // Re-seed empty clusters at the point farthest from its centre (then that point moves).
    for (int c = 0; c < k; ++c) {
      if (std::find(result.labels.begin(), result.labels.end(), c) != result.labels.end()) continue;
      std::size_t far = 0;
      for (std::size_t n = 1; n < n_points; ++n)
        if (own[n] > own[far]) far = n;
      if (!(own[far] > 0.0))
        throw DataError("kmeans: cluster " + std::to_string(c) + " is empty and every point "
                        "coincides with its centre (fewer distinct points than clusters)");
      result.labels[far] = c;
      result.centres[c] = x[far];
      own[far] = 0.0;
      changed = true;
    }
    for (int c = 0; c < k; ++c)
      result.centres[c] = karcher_mean<M>(x, result.labels, c, result.centres[c], options.mean);
    if (!changed) {
      result.converged = true;
      break;
    }
  }
  return result;
}

// A GMM from k-means clusters: priors = cluster sizes / N, each component the (regularised) MLE of
// its cluster's points (Table II row 1). A singular cluster covariance raises CovarianceError
// naming the cluster (use a regularisation, or fewer components).
template <Manifold M>
Gmm<M> gmm_from_clusters(std::span<const typename M::Point> data, const KMeansResult<M>& clusters,
                         const Regularization& regularization, const GaussNewtonOptions& mean = {}) {
  const std::size_t k = clusters.centres.size();
  std::vector<double> priors;
  std::vector<Gaussian<M>> components;
  for (std::size_t c = 0; c < k; ++c) {
    std::vector<double> w(data.size(), 0.0);
    double count = 0.0;
    for (std::size_t n = 0; n < data.size(); ++n)
      if (clusters.labels[n] == static_cast<int>(c)) w[n] = 1.0, count += 1.0;
    MleOptions<M> opts{mean, regularization, clusters.centres[c]};
    try {
      components.push_back(mle<M>(data, w, opts).gaussian);
    } catch (const CovarianceError& e) {
      throw CovarianceError("k-means initialisation: cluster " + std::to_string(c) + " (" +
                            std::to_string(static_cast<int>(count)) + " points): " + e.what());
    }
    priors.push_back(count / static_cast<double>(data.size()));
  }
  return Gmm<M>(std::move(priors), std::move(components));
}

// k-means++ then Lloyd, then gmm_from_clusters: the k-means initialisation of EM.
template <Manifold M, class Rng>
Gmm<M> init_kmeans(std::span<const typename M::Point> data, int k, Rng& rng,
                   const Regularization& regularization, const KMeansOptions& options = {}) {
  const KMeansResult<M> clusters = kmeans<M>(data, k, rng, options);
  return gmm_from_clusters<M>(data, clusters, regularization, options.mean);
}

}  // namespace riemlab
