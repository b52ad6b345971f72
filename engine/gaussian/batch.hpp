// The Riemannian Gaussian (eq. 6) evaluated at many points at once: likelihoods of data sets,
// heatmaps. Each value is bit for bit Gaussian::log_density (or mahalanobis_squared) at that point,
// with the same checks; large arrays are split over threads (BatchOptions, manifold/batch.hpp).
// On S^2 the whole of eq. (6) -- Log_mu (eq. 2), the quadratic form, the normaliser -- runs in the
// vectorised kernel of manifold/simd_sphere2.hpp; a bad point raises the DomainError of
// Gaussian::log_density prefixed with the operation and the point's index.
#pragma once

#include <algorithm>
#include <span>
#include <string_view>
#include <type_traits>

#include "engine/gaussian/gaussian.hpp"
#include "engine/manifold/batch.hpp"
#include "engine/manifold/simd_sphere2.hpp"

namespace riemlab {
namespace detail {

// out[i] = offset + factor * Log_mu(x_i)^T Sigma^-1 Log_mu(x_i) for i in [begin, end) on S^2;
// lanes the kernel flags are recomputed by `exact` (the per-point Gaussian function).
template <class Exact>
void s2_quadratic_range(const Eigen::Matrix2d& precision, const Sphere2::Rotation& rotation,
                        double offset, double factor, std::span<const Sphere2::Point> points,
                        std::span<double> out, std::size_t begin, std::size_t end,
                        std::string_view operation, const Exact& exact) {
  double flags[simd::kBlock];
  for (std::size_t b = begin; b < end; b += simd::kBlock) {
    const std::size_t m = std::min(simd::kBlock, end - b);
    if (!simd::s2_quadratic_block(rotation.data(), precision.data(), offset, factor,
                                  points[b].data(), &out[b], m, flags))
      continue;
    for (std::size_t j = 0; j < m; ++j)
      if (flags[j] != 0.0)
        out[b + j] = at_index(operation, b + j, [&] { return exact(points[b + j]); });
  }
}

// The loop shared by both functions: offset + factor * (squared Mahalanobis distance) on S^2,
// `exact` at every point elsewhere.
template <Manifold M, class Exact>
void gaussian_many(const Gaussian<M>& gaussian, std::span<const typename M::Point> points,
                   std::span<double> out, const BatchOptions& options, std::string_view operation,
                   double offset, double factor, const Exact& exact) {
  check_batch_sizes(points.size(), out.size(), operation);
  if constexpr (std::is_same_v<M, Sphere2>) {
    // R_e^mu as the Gaussian's own MapsAt computes it (the same function of the same mean).
    const Sphere2::Rotation rotation = Sphere2::rotation_from_origin(gaussian.mean());
    for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
      s2_quadratic_range(gaussian.precision(), rotation, offset, factor, points, out, begin, end,
                         operation, exact);
    });
  } else {
    for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        out[i] = at_index(operation, i, [&] { return exact(points[i]); });
    });
  }
}

}  // namespace detail

// The quadratic form of eq. (6) on S^2 for a Gaussian given only by what it needs: out[i] =
// offset + factor * v_i^T P v_i with v_i = Log_mu(x_i) = Log_e(R^T x_i) (eq. 2), R = R_e^mu and
// P = Sigma^-1 as given (e.g. a renderer's single-precision copy of a Gaussian, promoted back to
// double). Every point is checked as Sphere2::log checks its argument; a point at the cut locus
// raises Sphere2::log_e's DomainError, prefixed with the operation and the point's index.
inline void s2_quadratic_form_many(const Sphere2::Rotation& rotation,
                                   const Eigen::Matrix2d& precision, double offset, double factor,
                                   std::span<const Sphere2::Point> points, std::span<double> out,
                                   const BatchOptions& options = {}) {
  constexpr std::string_view op = "s2_quadratic_form_many";
  detail::check_batch_sizes(points.size(), out.size(), op);
  const auto exact = [&](const Sphere2::Point& x) {
    Sphere2::check_point(x, "S2 Log_g: argument x");
    const Sphere2::Tangent v = Sphere2::log_e(rotation.transpose() * x);
    return offset + factor * v.dot(precision * v);
  };
  detail::for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
    detail::s2_quadratic_range(precision, rotation, offset, factor, points, out, begin, end, op,
                               exact);
  });
}

// out[i] = Log_mu(x_i)^T Sigma^-1 Log_mu(x_i).
template <Manifold M>
void mahalanobis_squared_many(const Gaussian<M>& gaussian,
                              std::span<const typename M::Point> points, std::span<double> out,
                              const BatchOptions& options = {}) {
  detail::gaussian_many<M>(gaussian, points, out, options, "mahalanobis_squared_many", 0.0, 1.0,
                           [&](const typename M::Point& x) {
                             return gaussian.mahalanobis_squared(x);
                           });
}

// out[i] = log N_M(x_i; mu, Sigma) (eq. 6): log_normalizer - 1/2 (squared Mahalanobis distance).
template <Manifold M>
void log_density_many(const Gaussian<M>& gaussian, std::span<const typename M::Point> points,
                      std::span<double> out, const BatchOptions& options = {}) {
  detail::gaussian_many<M>(gaussian, points, out, options, "log_density_many",
                           gaussian.log_normalizer(), -0.5,
                           [&](const typename M::Point& x) { return gaussian.log_density(x); });
}

}  // namespace riemlab
