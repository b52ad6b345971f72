// Cartesian products of manifolds known at compile time (paper Sec. II-A, end): a typed view of
// the run-time product (manifold.hpp) with fixed-size points.
//
// Product<R1, S2> is R^1 x S^2: a point is the concatenation of the factors' points, (t, x, y, z),
// a tangent vector the concatenation of their tangent vectors, (dt, v1, v2), and every map of
// Table I works factor by factor; transport is block diagonal. Factors may themselves be products.
// The layout (sizes, offsets, the factors' types) is known at compile time; the maps are the
// run-time Manifold's.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include "engine/errors.hpp"
#include "engine/manifold/static_manifold.hpp"
#include "engine/typed/runtime_manifold.hpp"

namespace riemlab {

template <StaticManifold... Ms>
struct Product {
  static_assert(sizeof...(Ms) >= 1, "a product needs at least one factor");
  static constexpr std::size_t kFactors = sizeof...(Ms);
  static constexpr int kDim = (Ms::kDim + ...);
  static constexpr int kAmbientDim = (Ms::kAmbientDim + ...);
  using Point = Eigen::Matrix<double, kAmbientDim, 1>;
  using Tangent = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;

  template <std::size_t I>
  using Factor = std::tuple_element_t<I, std::tuple<Ms...>>;

  // Where factor i starts in a point (kPointOffset[i]) and in a tangent vector (kTangentOffset[I]).
  static constexpr std::array<int, kFactors + 1> kPointOffset = [] {
    std::array<int, kFactors + 1> o{};
    const int sizes[] = {Ms::kAmbientDim...};
    for (std::size_t i = 0; i < kFactors; ++i) o[i + 1] = o[i] + sizes[i];
    return o;
  }();
  static constexpr std::array<int, kFactors + 1> kTangentOffset = [] {
    std::array<int, kFactors + 1> o{};
    const int sizes[] = {Ms::kDim...};
    for (std::size_t i = 0; i < kFactors; ++i) o[i + 1] = o[i] + sizes[i];
    return o;
  }();

  static std::string name() {
    std::string n;
    ((n += (n.empty() ? "" : " x ") + Ms::name()), ...);
    return n;
  }

  // The factor I part of a point or a tangent vector (read-only or writable).
  template <std::size_t I, class V>
  static auto point(V&& x) {
    return x.template segment<Factor<I>::kAmbientDim>(kPointOffset[I]);
  }
  template <std::size_t I, class V>
  static auto tangent(V&& v) {
    return v.template segment<Factor<I>::kDim>(kTangentOffset[I]);
  }

  // Calls f(std::integral_constant<std::size_t, I>{}) for every factor I, in order.
  template <class F>
  static void for_each_factor(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (f(std::integral_constant<std::size_t, I>{}), ...);
    }(std::make_index_sequence<kFactors>{});
  }

  // The run-time product these types view (typed/runtime_manifold.hpp); every map of Table I
  // is its, factor by factor with each factor's kernel, transport block diagonal.
  static const riemlab::Manifold& manifold() { return runtime_manifold<Product>(); }

  static Point origin() { return manifold().origin(); }
  static Point exp(const Point& g, const Tangent& v) {
    Point x;
    manifold().exp(g, v, x);
    return x;
  }
  static Tangent log(const Point& g, const Point& x) {
    Tangent v;
    manifold().log(g, x, v);
    return v;
  }
  static Point action(const Point& g, const Point& h, const Point& p) {
    Point out;
    manifold().action(g, h, p, out);
    return out;
  }
  static Matrix transport(const Point& g, const Point& h) {
    Matrix r;
    manifold().transport(g, h, r);
    return r;
  }
  // The product metric: sqrt of the sum of the factors' squared distances.
  static double distance(const Point& g, const Point& h) { return manifold().distance(g, h); }
  static Point project(const Point& x) {
    Point out;
    manifold().project(x, out);
    return out;
  }
  static void check_point(const Point& x, std::string_view context) {
    manifold().check_point(x, context);
  }
};

// ---- Sub-products: the factors of a product selected by index --------------------------------

namespace detail {

template <class P, class Seq>
struct SelectFactors;

template <class P, std::size_t... I>
struct SelectFactors<P, std::index_sequence<I...>> {
  using type = Product<typename P::template Factor<I>...>;
};
// One factor stands for itself (the output of R1 x S2 given time is S2, not Product<S2>). A
// specialisation: std::conditional_t on Factor<(I + ...)> named a factor whose index is the sum
// of the indices, out of range (a compile error) for e.g. factors {2, 3} of a product of four.
template <class P, std::size_t I>
struct SelectFactors<P, std::index_sequence<I>> {
  using type = typename P::template Factor<I>;
};

template <std::size_t N, std::size_t... In>
constexpr auto complement_of() {
  std::array<std::size_t, N - sizeof...(In)> out{};
  std::size_t k = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (!((i == In) || ...)) out[k++] = i;
  return out;
}

template <auto Array, class Seq = std::make_index_sequence<Array.size()>>
struct ArrayToSequence;
template <auto Array, std::size_t... K>
struct ArrayToSequence<Array, std::index_sequence<K...>> {
  using type = std::index_sequence<Array[K]...>;
};

template <std::size_t... I>
constexpr bool strictly_increasing() {
  constexpr std::size_t v[] = {I...};
  for (std::size_t k = 1; k < sizeof...(I); ++k)
    if (v[k] <= v[k - 1]) return false;
  return true;
}

}  // namespace detail

// The tangent coordinates (kind = Tangent) or point coordinates (Point) of the factors Fs... of P,
// in order: the rows and columns a marginal or a conditioning takes.
enum class Coordinates { Tangent, Point };
template <class P, Coordinates kind, std::size_t... Fs>
constexpr auto coordinates_of() {
  constexpr int size =
      ((kind == Coordinates::Tangent ? P::template Factor<Fs>::kDim
                                     : P::template Factor<Fs>::kAmbientDim) + ... + 0);
  std::array<int, size> out{};
  int k = 0;
  for (std::size_t f : {Fs...}) {
    const auto& offset = kind == Coordinates::Tangent ? P::kTangentOffset : P::kPointOffset;
    for (int j = offset[f]; j < offset[f + 1]; ++j) out[k++] = j;
  }
  return out;
}

// The factors In... of the product P, as a manifold (a single factor stands for itself).
template <class P, std::size_t... In>
using SubProduct = typename detail::SelectFactors<P, std::index_sequence<In...>>::type;

// The index sequence of the factors of P that are not among In...
template <class P, std::size_t... In>
using ComplementFactors =
    typename detail::ArrayToSequence<detail::complement_of<P::kFactors, In...>()>::type;

}  // namespace riemlab
