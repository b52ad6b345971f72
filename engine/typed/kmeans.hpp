// k-means++ and the GMM it initialises, on a manifold type known at compile time: typed front
// ends of mixture/kmeans.hpp.
#pragma once

#include <span>

#include "engine/mixture/kmeans.hpp"
#include "engine/typed/gmm.hpp"

namespace riemlab {

namespace detail {
template <class M>
KMeansResult<riemlab::Manifold> runtime_clusters(const KMeansResult<M>& c) {
  KMeansResult<riemlab::Manifold> r{{}, c.labels, c.iterations, c.converged};
  for (const auto& x : c.centres) r.centres.emplace_back(x);
  return r;
}
}  // namespace detail

template <StaticManifold M, class Rng>
KMeansResult<M> kmeans(std::span<const typename M::Point> data, int k, Rng& rng,
                       const KMeansOptions& options = {}) {
  const KMeansResult<riemlab::Manifold> r =
      riemlab::kmeans(runtime_manifold<M>(), columns<M>(data), k, rng, options);
  KMeansResult<M> out{{}, r.labels, r.iterations, r.converged};
  for (const Eigen::VectorXd& c : r.centres) out.centres.emplace_back(c);
  return out;
}

template <StaticManifold M>
Gmm<M> gmm_from_clusters(std::span<const typename M::Point> data, const KMeansResult<M>& clusters,
                         const Regularization& regularization, const GaussNewtonOptions& mean = {}) {
  return Gmm<M>(riemlab::gmm_from_clusters(runtime_manifold<M>(), columns<M>(data),
                                           detail::runtime_clusters(clusters), regularization,
                                           mean));
}

template <StaticManifold M, class Rng>
Gmm<M> init_kmeans(std::span<const typename M::Point> data, int k, Rng& rng,
                   const Regularization& regularization, const KMeansOptions& options = {}) {
  return Gmm<M>(riemlab::init_kmeans(runtime_manifold<M>(), columns<M>(data), k, rng,
                                     regularization, options));
}

}  // namespace riemlab
