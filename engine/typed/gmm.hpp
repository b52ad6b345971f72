// A GMM (Sec. III-C) on a manifold type known at compile time: a typed front end of
// Gmm<Manifold> (mixture/gmm.hpp).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/mixture/gmm.hpp"
#include "engine/typed/gaussian.hpp"

namespace riemlab {

template <class M>
class Gmm {
 public:
  using Point = typename M::Point;
  using Runtime = riemlab::Gmm<riemlab::Manifold>;

  // Validates as Gmm<Manifold> does: throws DataError or DimensionError.
  Gmm(std::vector<double> priors, std::vector<Gaussian<M>> components)
      : Gmm(make(std::move(priors), components)) {}

  // A run-time GMM on this manifold (DimensionError for another).
  explicit Gmm(Runtime g) : impl_(std::move(g)) {
    if (!(impl_.manifold() == runtime_manifold<M>()))
      throw DimensionError("Gmm on " + M::name() + ": given a GMM on " + impl_.manifold().name());
    for (const auto& c : impl_.components()) components_.emplace_back(c);
  }

  std::size_t size() const { return components_.size(); }
  const std::vector<double>& priors() const { return impl_.priors(); }
  double prior(std::size_t k) const { return impl_.prior(k); }
  const std::vector<Gaussian<M>>& components() const { return components_; }
  const Gaussian<M>& component(std::size_t k) const { return components_.at(k); }
  const Runtime& runtime() const { return impl_; }

  double log_joint(const Point& x, std::span<double> out) const { return impl_.log_joint(x, out); }
  double log_density(const Point& x) const { return impl_.log_density(x); }
  double density(const Point& x) const { return impl_.density(x); }
  std::vector<double> responsibilities(const Point& x) const { return impl_.responsibilities(x); }
  double average_log_likelihood(std::span<const Point> data) const {
    return impl_.average_log_likelihood(columns<M>(data));
  }

 private:
  static Runtime make(std::vector<double> priors, const std::vector<Gaussian<M>>& components) {
    if (components.empty()) throw DataError("Gmm on " + M::name() + ": no components");
    std::vector<riemlab::Gaussian<riemlab::Manifold>> runtime;
    runtime.reserve(components.size());
    for (const Gaussian<M>& g : components) runtime.push_back(g.runtime());
    return Runtime(std::move(priors), std::move(runtime));
  }

  Runtime impl_;
  std::vector<Gaussian<M>> components_;
};

}  // namespace riemlab
