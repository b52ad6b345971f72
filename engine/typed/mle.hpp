// The weighted MLE (eq. 7; Table II row 1) of fixed-size points: a typed front end of
// riemlab::mle (gaussian/mle.hpp).
#pragma once

#include <span>
#include <vector>

#include "engine/gaussian/mle.hpp"
#include "engine/typed/gaussian.hpp"

namespace riemlab {

namespace detail {
template <class M>
MleOptions<riemlab::Manifold> runtime_options(const MleOptions<M>& o) {
  MleOptions<riemlab::Manifold> r{o.gauss_newton, o.regularization, {}};
  if (o.initial) r.initial = Eigen::VectorXd(*o.initial);
  return r;
}
}  // namespace detail

template <StaticManifold M>
Estimate<M> mle(std::span<const typename M::Point> points, std::span<const double> weights = {},
                const MleOptions<M>& options = {}) {
  return detail::typed<M>(riemlab::mle(runtime_manifold<M>(), columns<M>(points), weights,
                                       detail::runtime_options(options)));
}

template <StaticManifold M>
Estimate<M> mle(const std::vector<typename M::Point>& points,
                const std::vector<double>& weights = {}, const MleOptions<M>& options = {}) {
  return mle<M>(std::span<const typename M::Point>(points), std::span<const double>(weights),
                options);
}

}  // namespace riemlab
