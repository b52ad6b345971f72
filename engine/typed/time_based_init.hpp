// The time-based initialisation of a GMM (Sec. IV) on a manifold type known at compile time: a
// typed front end of mixture/time_based_init.hpp.
#pragma once

#include <span>
#include <type_traits>

#include "engine/manifold/product.hpp"
#include "engine/mixture/time_based_init.hpp"
#include "engine/typed/gmm.hpp"

namespace riemlab {

namespace detail {
template <class M>
TimeBasedOptions<riemlab::Manifold> runtime_options(const TimeBasedOptions<M>& o) {
  TimeBasedOptions<riemlab::Manifold> r{o.regularization, o.bins, o.mean, {}};
  if (o.initial_mean) r.initial_mean = Eigen::VectorXd(*o.initial_mean);
  return r;
}
}  // namespace detail

// The time-based GMM of `data` with the times `t` given separately (one per point).
template <StaticManifold M>
Gmm<M> init_time_based(std::span<const typename M::Point> data, std::span<const double> t, int k,
                       const TimeBasedOptions<M>& options = {}) {
  return Gmm<M>(riemlab::init_time_based(runtime_manifold<M>(), columns<M>(data), t, k,
                                         detail::runtime_options(options)));
}

// The time-based GMM on a product whose factor T (an R1) is the time.
template <std::size_t T, class P>
Gmm<P> init_time_based(std::span<const typename P::Point> data, int k,
                       const TimeBasedOptions<P>& options = {}) {
  static_assert(std::is_same_v<typename P::template Factor<T>, R1>,
                "init_time_based<T>: factor T of the product must be R1 (the time)");
  return Gmm<P>(riemlab::init_time_based(runtime_manifold<P>(), columns<P>(data),
                                         detail::runtime_factors<P>({T}).front(), k,
                                         detail::runtime_options(options)));
}

}  // namespace riemlab
