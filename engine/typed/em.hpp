// EM for a GMM (Sec. III-C) on a manifold type known at compile time: a typed front end of
// riemlab::fit_em (mixture/em.hpp).
#pragma once

#include <span>
#include <vector>

#include "engine/mixture/em.hpp"
#include "engine/typed/gmm.hpp"

namespace riemlab {

template <StaticManifold M>
EmFit<M> fit_em(std::span<const typename M::Point> data, const Gmm<M>& initial,
                const EmOptions& options = {}) {
  EmFit<riemlab::Manifold> fit = riemlab::fit_em(columns<M>(data), initial.runtime(), options);
  return {Gmm<M>(std::move(fit.gmm)), std::move(fit.report)};
}

template <StaticManifold M>
EmFit<M> fit_em(const std::vector<typename M::Point>& data, const Gmm<M>& initial,
                const EmOptions& options = {}) {
  return fit_em<M>(std::span<const typename M::Point>(data), initial, options);
}

}  // namespace riemlab
