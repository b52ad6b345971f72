// The maps of Table I at one fixed base point g, for the factor kernels.
//
// Log_g and Exp_g (eqs. 1-2) at a fixed g are what likelihoods, MLE iterations and plots evaluate
// over and over. MapsAt<M> validates g once and keeps what depends on g alone: for S^2 the
// rotation R_e^g (the tangent basis of eq. 5), for S^3 the inverse g^-1. Its results are bit for
// bit those of M::log(g, x) and M::exp(g, v), with the same checks and messages for the
// per-point arguments (x off the manifold or at the cut locus, a non-finite v). The run-time
// Manifold has its own MapsAt<Manifold> (manifold.hpp), built on these.
#pragma once

#include <string_view>

#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab {

// Any other manifold type: forwards to M (nothing to precompute).
template <class M>
class MapsAt {
 public:
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;

  // g is checked by M::log and M::exp on every call.
  explicit MapsAt(const Point& g, std::string_view /*context*/ = {}) : g_(g) {}

  const Point& base() const { return g_; }
  Tangent log(const Point& x) const { return M::log(g_, x); }
  // For an x already validated by the caller (e.g. data checked once on entry).
  Tangent log_unchecked(const Point& x) const { return M::log(g_, x); }
  Point exp(const Tangent& v) const { return M::exp(g_, v); }

 private:
  Point g_;
};

// S^2: Log_g(x) = Log_e(R_e^g^T x), Exp_g(v) = R_e^g Exp_e(v) (eqs. 1-2) with R_e^g computed once.
// The rare inputs Sphere2::log / exp reject (x at the cut locus, a non-finite v) are passed to
// them, so that the error and its message are theirs exactly.
template <>
class MapsAt<Sphere2> {
 public:
  using Point = Sphere2::Point;
  using Tangent = Sphere2::Tangent;

  // context names g in the DomainError raised when it is not on S^2.
  explicit MapsAt(const Point& g, std::string_view context = "S2 Log_g: base point g");

  const Point& base() const { return g_; }
  const Sphere2::Rotation& rotation() const { return rotation_; }
  Tangent log(const Point& x) const;
  // For an x already validated by the caller (e.g. data checked once on entry); at the cut locus
  // Sphere2::log_e raises its DomainError.
  Tangent log_unchecked(const Point& x) const;
  Point exp(const Tangent& v) const;

 private:
  Point g_;
  Sphere2::Rotation rotation_;
};

// S^3: Log_g(q) = Log_e(g^-1 * q), Exp_g(v) = g * Exp_e(v) (eqs. 1-2) with g^-1 computed once.
template <>
class MapsAt<UnitQuaternion> {
 public:
  using Point = UnitQuaternion::Point;
  using Tangent = UnitQuaternion::Tangent;

  explicit MapsAt(const Point& g, std::string_view context = "S3 Log_g: base point g");

  const Point& base() const { return g_; }
  Tangent log(const Point& q) const;
  Tangent log_unchecked(const Point& q) const;
  Point exp(const Tangent& v) const;

 private:
  Point g_;
  Point inverse_;
};

}  // namespace riemlab
