// k-means++ and Lloyd on a run-time manifold, and the GMM from its clusters (kmeans.hpp).
#include "engine/mixture/kmeans.hpp"

#include <algorithm>
#include <string>

#include "engine/gaussian/mle.hpp"

namespace riemlab {
namespace {

// The Karcher (Frechet) mean of the points with labels[n] == cluster: Table II row 1 without the
// covariance, started at `start`.
Eigen::VectorXd karcher_mean(const Manifold& m, const Eigen::MatrixXd& x,
                             const std::vector<int>& labels, int cluster, Eigen::VectorXd start,
                             const GaussNewtonOptions& options) {
  ConvergenceReport report;
  Eigen::VectorXd delta(m.dim()), v(m.dim());
  for (;;) {
    delta.setZero();
    int count = 0;
    for (Eigen::Index n = 0; n < x.cols(); ++n)
      if (labels[n] == cluster) {
        m.log(start, x.col(n), v);
        delta += v;
        ++count;
      }
    if (count == 0)
      throw DataError("karcher_mean: cluster " + std::to_string(cluster) + " is empty");
    delta /= static_cast<double>(count);
    start = m.exp(start, delta);
    if (detail::record_step(report, delta.norm(), options, "k-means centre")) break;
  }
  detail::finish(report, options, "k-means centre");
  return start;
}

}  // namespace

namespace detail {

KMeans::KMeans(const Manifold& m, ConstMatrixRef data, int k, const KMeansOptions& options)
    : m_(m), k_(k), options_(options) {
  if (k < 1)
    throw DataError("kmeans: the number of clusters must be >= 1 (got " + std::to_string(k) + ")");
  if (data.cols() < k)
    throw DataError("kmeans: " + std::to_string(data.cols()) + " data points for " +
                    std::to_string(k) + " clusters (need at least one point per cluster)");
  check_options(options.mean, "kmeans");
  m.check_point_size(data.rows(), "kmeans: data points");
  x_.resize(data.rows(), data.cols());
  for (Eigen::Index n = 0; n < data.cols(); ++n) {
    m.check_point(data.col(n), "kmeans: data point " + std::to_string(n));
    m.project(data.col(n), x_.col(n));
  }
  d2_.assign(x_.cols(), 0.0);
}

void KMeans::add_centre(Eigen::Index chosen) {
  result_.centres.push_back(x_.col(chosen));
  for (Eigen::Index n = 0; n < x_.cols(); ++n) {
    const double d = m_.distance(result_.centres.back(), x_.col(n));
    d2_[n] = result_.centres.size() == 1 ? d * d : std::min(d2_[n], d * d);
  }
}

void KMeans::first_centre(Eigen::Index n) { add_centre(n); }

double KMeans::mass() const {
  double total = 0.0;
  for (double v : d2_) total += v;
  if (!(total > 0.0))
    throw DataError("kmeans: the data have fewer than " + std::to_string(k_) +
                    " distinct points (all remaining points coincide with the " +
                    std::to_string(result_.centres.size()) + " centres chosen so far)");
  return total;
}

void KMeans::next_centre(double r) {
  Eigen::Index chosen = 0;
  double acc = 0.0;
  for (Eigen::Index n = 0; n < x_.cols(); ++n) {
    acc += d2_[n];
    if (d2_[n] > 0.0) chosen = n;  // last candidate with positive mass (guards rounding at the end)
    if (acc >= r && d2_[n] > 0.0) break;
  }
  add_centre(chosen);
}

KMeansResult<Manifold> KMeans::finish() {
  KMeansResult<Manifold>& result = result_;
  const Eigen::Index n_points = x_.cols();
  result.labels.assign(n_points, -1);
  std::vector<double> own(n_points);  // distance of each point to its assigned centre
  while (result.iterations < options_.max_iterations) {
    ++result.iterations;
    bool changed = false;
    for (Eigen::Index n = 0; n < n_points; ++n) {
      int best = 0;
      double best_d = m_.distance(result.centres[0], x_.col(n));
      for (int c = 1; c < k_; ++c) {
        const double d = m_.distance(result.centres[c], x_.col(n));
        if (d < best_d) best = c, best_d = d;
      }
      own[n] = best_d;
      if (result.labels[n] != best) result.labels[n] = best, changed = true;
    }
    // Re-seed empty clusters at the point farthest from its centre (then that point moves).
    for (int c = 0; c < k_; ++c) {
      if (std::find(result.labels.begin(), result.labels.end(), c) != result.labels.end()) continue;
      Eigen::Index far = 0;
      for (Eigen::Index n = 1; n < n_points; ++n)
        if (own[n] > own[far]) far = n;
      if (!(own[far] > 0.0))
        throw DataError("kmeans: cluster " + std::to_string(c) + " is empty and every point "
                        "coincides with its centre (fewer distinct points than clusters)");
      result.labels[far] = c;
      result.centres[c] = x_.col(far);
      own[far] = 0.0;
      changed = true;
    }
    for (int c = 0; c < k_; ++c)
      result.centres[c] = karcher_mean(m_, x_, result.labels, c, result.centres[c], options_.mean);
    if (!changed) {
      result.converged = true;
      break;
    }
  }
  return std::move(result_);
}

}  // namespace detail

Gmm<Manifold> gmm_from_clusters(const Manifold& m, ConstMatrixRef data,
                                const KMeansResult<Manifold>& clusters,
                                const Regularization& regularization,
                                const GaussNewtonOptions& mean) {
  const std::size_t k = clusters.centres.size();
  std::vector<double> priors;
  std::vector<Gaussian<Manifold>> components;
  for (std::size_t c = 0; c < k; ++c) {
    std::vector<double> w(data.cols(), 0.0);
    double count = 0.0;
    for (Eigen::Index n = 0; n < data.cols(); ++n)
      if (clusters.labels[n] == static_cast<int>(c)) w[n] = 1.0, count += 1.0;
    MleOptions<Manifold> opts{mean, regularization, clusters.centres[c]};
    try {
      components.push_back(mle(m, data, w, opts).gaussian);
    } catch (const CovarianceError& e) {
      throw CovarianceError("k-means initialisation: cluster " + std::to_string(c) + " (" +
                            std::to_string(static_cast<int>(count)) + " points): " + e.what());
    }
    priors.push_back(count / static_cast<double>(data.cols()));
  }
  return Gmm<Manifold>(std::move(priors), std::move(components));
}

}  // namespace riemlab
