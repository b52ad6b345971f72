// A manifold known at compile time: a stateless type with static maps over fixed-size Eigen
// types (R^d, S^2, S^3: the factor kernels; Product<...>: a typed view of a run-time product).
//   Point    a point in the ambient coordinates (R^d: d, S^2: 3, S^3: 4 numbers)
//   Tangent  a tangent vector in the basis of the tangent space at some point (eq. 5)
//   Matrix   a d x d matrix in those coordinates (covariances, transports)
// with the maps of Table I: exp(g, v) (eq. 1), log(g, x) (eq. 2), action(g, h, p), transport(g,
// h) (eqs. 3-4, v_h = R v_g), distance(g, h), origin(), project(x), check_point(x, context).
// The typed front ends (engine/typed/) take such types; the engine itself works on the run-time
// Manifold (manifold.hpp).
#pragma once

#include <concepts>
#include <string>
#include <string_view>

namespace riemlab {

template <class M>
concept StaticManifold = requires {
  typename M::Point;
  typename M::Tangent;
  typename M::Matrix;
  { M::kDim } -> std::convertible_to<int>;
  { M::kAmbientDim } -> std::convertible_to<int>;
  { M::name() } -> std::convertible_to<std::string>;
} && requires(const typename M::Point& g, const typename M::Tangent& v, std::string_view ctx) {
  { M::origin() } -> std::same_as<typename M::Point>;
  { M::exp(g, v) } -> std::same_as<typename M::Point>;
  { M::log(g, g) } -> std::same_as<typename M::Tangent>;
  { M::action(g, g, g) } -> std::same_as<typename M::Point>;
  { M::transport(g, g) } -> std::same_as<typename M::Matrix>;
  { M::distance(g, g) } -> std::convertible_to<double>;
  { M::project(g) } -> std::same_as<typename M::Point>;
  M::check_point(g, ctx);
};

}  // namespace riemlab
