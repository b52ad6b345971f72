// k-means on a manifold with the geodesic distance |Log_x(y)|, seeded by k-means++, and the GMM it
// initialises (an alternative to the time-based initialisation of time_based_init.hpp).
//
// Seeding (k-means++): the first centre is a data point drawn uniformly; each next one a data
// point drawn with probability proportional to the squared distance to its nearest centre.
// Lloyd iterations: assign every point to its nearest centre, move every centre to the Karcher
// mean of its points (the mean of Table II row 1, Gauss-Newton), until no label changes. A
// cluster that loses all its points is re-seeded at the point farthest from its own centre
// (documented, deterministic); fewer distinct points than clusters is a DataError.
//
// Only the draws depend on the random generator's type (a template here); the rest is compiled
// once (kmeans.cpp).
#pragma once

#include <random>
#include <vector>

#include "engine/gaussian/covariance.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab {

struct KMeansOptions {
  int max_iterations = 100;           // Lloyd iterations cap (reaching it is reported, not thrown)
  GaussNewtonOptions mean{};          // the Karcher mean of each cluster
};

template <class M>
struct KMeansResult {
  std::vector<typename M::Point> centres;
  std::vector<int> labels;  // labels[n] = the cluster of data point n
  int iterations = 0;
  bool converged = false;   // no label changed in the last iteration
};

namespace detail {

// The k-means++ seeding and the Lloyd iterations on validated points, between the draws.
class KMeans {
 public:
  // Checks k, the options and the points (the columns of data).
  KMeans(const Manifold& m, ConstMatrixRef data, int k, const KMeansOptions& options);

  Eigen::Index points() const { return x_.cols(); }
  bool seeded() const { return static_cast<int>(result_.centres.size()) == k_; }
  // The first centre: point n (drawn uniformly).
  void first_centre(Eigen::Index n);
  // The sum of the squared distances to the nearest centre; DataError when it is 0 (fewer
  // distinct points than clusters).
  double mass() const;
  // The next centre: the point where the running sum of squared distances reaches r in [0, mass).
  void next_centre(double r);
  // Lloyd iterations from the seeded centres.
  KMeansResult<Manifold> finish();

 private:
  Manifold m_;
  Eigen::MatrixXd x_;
  int k_;
  KMeansOptions options_;
  KMeansResult<Manifold> result_;
  std::vector<double> d2_;  // squared distance of each point to its nearest centre so far
  void add_centre(Eigen::Index n);
};

}  // namespace detail

// k-means++ seeding with draws from rng, then Lloyd iterations.
template <class Rng>
KMeansResult<Manifold> kmeans(const Manifold& m, ConstMatrixRef data, int k, Rng& rng,
                              const KMeansOptions& options = {}) {
  detail::KMeans run(m, data, k, options);
  std::uniform_int_distribution<std::size_t> pick(0, static_cast<std::size_t>(run.points()) - 1);
  run.first_centre(static_cast<Eigen::Index>(pick(rng)));
  while (!run.seeded()) {
    std::uniform_real_distribution<double> u(0.0, run.mass());
    run.next_centre(u(rng));
  }
  return run.finish();
}

// A GMM from k-means clusters: priors = cluster sizes / N, each component the (regularised) MLE of
// its cluster's points (Table II row 1). A singular cluster covariance raises CovarianceError
// naming the cluster (use a regularisation, or fewer components).
Gmm<Manifold> gmm_from_clusters(const Manifold& m, ConstMatrixRef data,
                                const KMeansResult<Manifold>& clusters,
                                const Regularization& regularization,
                                const GaussNewtonOptions& mean = {});

// k-means++ then Lloyd, then gmm_from_clusters: the k-means initialisation of EM.
template <class Rng>
Gmm<Manifold> init_kmeans(const Manifold& m, ConstMatrixRef data, int k, Rng& rng,
                          const Regularization& regularization,
                          const KMeansOptions& options = {}) {
  return gmm_from_clusters(m, data, kmeans(m, data, k, rng, options), regularization,
                           options.mean);
}

}  // namespace riemlab
