// The Riemannian Gaussian (eq. 6) evaluated at many points at once: likelihoods of data sets,
// heatmaps. Each value is bit for bit Gaussian::log_density (or mahalanobis_squared) at that point,
// with the same checks; large arrays are split over threads (BatchOptions, manifold/batch.hpp).
#pragma once

#include <span>

#include "engine/gaussian/gaussian.hpp"
#include "engine/manifold/batch.hpp"

namespace riemlab {

// out[i] = Log_mu(x_i)^T Sigma^-1 Log_mu(x_i).
template <Manifold M>
void mahalanobis_squared_many(const Gaussian<M>& gaussian,
                              std::span<const typename M::Point> points, std::span<double> out,
                              const BatchOptions& options = {}) {
  detail::check_batch_sizes(points.size(), out.size(), "mahalanobis_squared_many");
  detail::for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) out[i] = gaussian.mahalanobis_squared(points[i]);
  });
}

// out[i] = log N_M(x_i; mu, Sigma) (eq. 6).
template <Manifold M>
void log_density_many(const Gaussian<M>& gaussian, std::span<const typename M::Point> points,
                      std::span<double> out, const BatchOptions& options = {}) {
  detail::check_batch_sizes(points.size(), out.size(), "log_density_many");
  detail::for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) out[i] = gaussian.log_density(points[i]);
  });
}

}  // namespace riemlab
