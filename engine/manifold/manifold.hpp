// What a manifold is to the engine (paper Sec. II-A, Table I).
//
// A manifold is a stateless type with static functions over fixed-size Eigen types:
//   Point    a point in the ambient coordinates (R^d: d, S^2: 3, S^3: 4 numbers)
//   Tangent  a tangent vector in the local basis of the tangent space at some point (d numbers)
//   Matrix   a d x d matrix in those coordinates (covariances, transports)
// and the maps of Table I:
//   exp(g, v)           Exp_g(v): tangent vector at g -> point                    (eq. 1)
//   log(g, x)           Log_g(x): point -> tangent vector at g                      (eq. 2)
//   action(g, h, p)     A_g^h(p): moves p, given relative to g, to the same place relative to h
//   transport(g, h)     parallel transport T_g -> T_h as a matrix R: v_h = R v_g   (eqs. 3-4)
//   distance(g, h)      |Log_g(h)|
//   origin()            the point e at which the tangent bases are defined (eq. 5)
//   check_point(x, ctx) throws DomainError if x is not on the manifold (see kPointTolerance)
//   project(x)          the nearest point on the manifold (normalisation for spheres)
// Covariances live in the tangent space at their mean and move only by transport.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <string>
#include <string_view>

#include "engine/errors.hpp"

namespace riemlab {

// A point of a sphere is accepted when its norm is 1 within this tolerance; beyond it the engine
// raises DomainError. Points within it are used as given (entry points such as Gaussian and mle
// normalise them first).
inline constexpr double kPointTolerance = 1e-6;

// Log_g(x) on S^2 is undefined at the antipode x = -g (every direction is a shortest geodesic).
// The engine raises DomainError when x is within this angle (radians) of -g.
inline constexpr double kCutLocusTolerance = 1e-12;

// Exp_g(v) needs a finite v: a NaN or infinite tangent vector raises DomainError naming it
// (never a silent NaN point).
template <class Derived>
void check_tangent(const Eigen::MatrixBase<Derived>& v, std::string_view context) {
  if (!v.allFinite())
    throw DomainError(std::string(context) + ": tangent vector " + format(v) + " is not finite");
}

template <class M>
concept Manifold = requires {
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
