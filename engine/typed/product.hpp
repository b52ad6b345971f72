// The product of Gaussians (eqs. 12-15; Table II row 2) on a manifold type known at compile
// time: a typed front end of riemlab::product (gaussian/product.hpp).
#pragma once

#include <span>
#include <vector>

#include "engine/gaussian/product.hpp"
#include "engine/typed/gaussian.hpp"

namespace riemlab {

namespace detail {
template <class M>
std::vector<const riemlab::Gaussian<riemlab::Manifold>*> runtime_pointers(
    std::span<const Gaussian<M>> factors) {
  std::vector<const riemlab::Gaussian<riemlab::Manifold>*> out;
  out.reserve(factors.size());
  for (const Gaussian<M>& g : factors) out.push_back(&g.runtime());
  return out;
}
}  // namespace detail

template <StaticManifold M>
double product_log_likelihood(std::span<const Gaussian<M>> factors, const typename M::Point& x) {
  return riemlab::product_log_likelihood(detail::runtime_pointers(factors), x);
}

template <StaticManifold M>
Estimate<M> product(std::span<const Gaussian<M>> factors, const ProductOptions<M>& options = {}) {
  ProductOptions<riemlab::Manifold> o{options.gauss_newton, options.parallel_transport, {}};
  if (options.initial) o.initial = Eigen::VectorXd(*options.initial);
  return detail::typed<M>(riemlab::product(detail::runtime_pointers(factors), o));
}

template <StaticManifold M>
Estimate<M> product(const std::vector<Gaussian<M>>& factors,
                    const ProductOptions<M>& options = {}) {
  return product<M>(std::span<const Gaussian<M>>(factors), options);
}

}  // namespace riemlab
