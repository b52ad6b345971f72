// Log_g(x) for one base point g and many points x: the inner loop of EM (every data point against
// every component, eqs. 6-7), prepared once per base point.
//
// LogAt<M>(g)(x) equals M::log(g, x) (Table I) but does the work that depends on g only once:
// on S2 the rotation R_e^g (Log_g(x) = Log_e(R_e^g^T x)), on S3 the matrix of left multiplication
// by g^-1 (Log_g(q) = Log_e(g^-1 q)); products work factor by factor. The points x are not
// checked again: callers pass points they validated and projected (as fit_em does); g is checked
// once here. Any other manifold falls back to M::log.
#pragma once

#include <tuple>
#include <utility>

#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab::detail {

template <class M>
class LogAt {
 public:
  explicit LogAt(const typename M::Point& g) : g_(g) {}
  typename M::Tangent operator()(const typename M::Point& x) const { return M::log(g_, x); }

 private:
  typename M::Point g_;
};

template <int D>
class LogAt<Euclidean<D>> {
 public:
  using E = Euclidean<D>;
  explicit LogAt(const typename E::Point& g) : g_(g) { E::check_point(g, "Log_g: base point g"); }
  typename E::Tangent operator()(const typename E::Point& x) const { return x - g_; }

 private:
  typename E::Point g_;
};

template <>
class LogAt<S2> {
 public:
  explicit LogAt(const S2::Point& g) {
    S2::check_point(g, "S2 Log_g: base point g");
    to_origin_ = S2::rotation_from_origin(g).transpose();
  }
  S2::Tangent operator()(const S2::Point& x) const { return S2::log_e(to_origin_ * x); }

 private:
  S2::Rotation to_origin_;
};

template <>
class LogAt<S3> {
 public:
  explicit LogAt(const S3::Point& g) {
    S3::check_point(g, "S3 Log_g: base point g");
    left_inverse_ = S3::left_matrix(S3::inverse(g));
  }
  S3::Tangent operator()(const S3::Point& q) const { return S3::log_e(left_inverse_ * q); }

 private:
  Eigen::Matrix4d left_inverse_;
};

template <Manifold... Ms>
class LogAt<Product<Ms...>> {
 public:
  using P = Product<Ms...>;
  explicit LogAt(const typename P::Point& g)
      : factors_(make(g, std::make_index_sequence<sizeof...(Ms)>{})) {}

  typename P::Tangent operator()(const typename P::Point& x) const {
    typename P::Tangent v;
    P::for_each_factor([&](auto i) {
      constexpr std::size_t I = decltype(i)::value;
      using F = typename P::template Factor<I>;
      P::template tangent<I>(v) = std::get<I>(factors_)(typename F::Point(P::template point<I>(x)));
    });
    return v;
  }

 private:
  template <std::size_t... I>
  static std::tuple<LogAt<Ms>...> make(const typename P::Point& g, std::index_sequence<I...>) {
    return {LogAt<Ms>(typename Ms::Point(P::template point<I>(g)))...};
  }
  std::tuple<LogAt<Ms>...> factors_;
};

}  // namespace riemlab::detail
