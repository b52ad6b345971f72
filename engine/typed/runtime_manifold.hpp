// The run-time Manifold behind each compile-time manifold type, and the conversions between
// their fixed-size values and the engine's arrays: what the typed front ends (engine/typed/) are
// made of.
//
// runtime_manifold<S2>() is the Manifold "S2", runtime_manifold<Product<R1, S2>>() "R1xS2" (a
// product of products is flattened: its factors are R^n, S^2 and S^3). A span of fixed-size points
// is the engine's ambient x N matrix as it is, without a copy (columns<M>).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"
#include "engine/manifold/static_manifold.hpp"

namespace riemlab {

template <StaticManifold... Ms>
struct Product;

namespace detail {

template <class M>
struct RuntimeOf;

template <>
struct RuntimeOf<Sphere2> {
  static const Manifold& get() { return Manifold::sphere2(); }
};
template <>
struct RuntimeOf<UnitQuaternion> {
  static const Manifold& get() { return Manifold::sphere3(); }
};
template <int D>
struct RuntimeOf<Euclidean<D>> {
  static const Manifold& get() {
    static const Manifold m = Manifold::euclidean(D);
    return m;
  }
};
template <class... Ms>
struct RuntimeOf<Product<Ms...>> {
  static const Manifold& get() {
    static const Manifold m = (RuntimeOf<Ms>::get() * ...);
    return m;
  }
};

}  // namespace detail

template <class M>
const Manifold& runtime_manifold() {
  return detail::RuntimeOf<M>::get();
}

// The points as the columns of an ambient x N matrix, in place.
template <class M>
Eigen::Map<const Eigen::MatrixXd> columns(std::span<const typename M::Point> points) {
  static_assert(sizeof(typename M::Point) == M::kAmbientDim * sizeof(double));
  return {points.empty() ? nullptr : points.data()->data(), M::kAmbientDim,
          static_cast<Eigen::Index>(points.size())};
}
template <class Vector>
Eigen::Map<Eigen::MatrixXd> columns(std::span<Vector> vectors) {
  static_assert(sizeof(Vector) == Vector::RowsAtCompileTime * sizeof(double));
  return {vectors.empty() ? nullptr : vectors.data()->data(), Vector::RowsAtCompileTime,
          static_cast<Eigen::Index>(vectors.size())};
}

// The columns of a matrix as fixed-size vectors.
template <class Vector>
std::vector<Vector> vectors_of(const Eigen::MatrixXd& m) {
  std::vector<Vector> out(m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j) out[j] = m.col(j);
  return out;
}

namespace detail {

// The run-time factors of the compile-time factors `fixed` of P (a factor that is itself a
// product stands for its own factors), in order.
template <class P>
std::vector<int> runtime_factors(std::initializer_list<std::size_t> fixed) {
  std::vector<int> first{0};
  P::for_each_factor([&](auto i) {
    using F = typename P::template Factor<decltype(i)::value>;
    first.push_back(first.back() + runtime_manifold<F>().factor_count());
  });
  std::vector<int> out;
  for (std::size_t f : fixed)
    for (int k = first[f]; k < first[f + 1]; ++k) out.push_back(k);
  return out;
}

}  // namespace detail
}  // namespace riemlab
