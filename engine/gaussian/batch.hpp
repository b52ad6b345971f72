// The Riemannian Gaussian (eq. 6) evaluated at many points at once: likelihoods of data sets,
// heatmaps. Each value is bit for bit Gaussian::log_density (or mahalanobis_squared) at that
// point, with the same checks; large arrays are split over threads (BatchOptions,
// manifold/batch.hpp). On a single S^2 factor the whole of eq. (6) -- Log_mu (eq. 2), the
// quadratic form, the normaliser -- runs in the vectorised kernel of manifold/simd_sphere2.hpp; a
// bad point raises the DomainError of Gaussian::log_density prefixed with the operation and the
// point's index.
#pragma once

#include <Eigen/Core>
#include <span>

#include "engine/gaussian/gaussian.hpp"
#include "engine/manifold/batch.hpp"

namespace riemlab {

// out[i] = Log_mu(x_i)^T Sigma^-1 Log_mu(x_i), x_i the columns of points.
void mahalanobis_squared_many(const Gaussian<Manifold>& gaussian, ConstMatrixRef points,
                              Eigen::Ref<Eigen::VectorXd> out, const BatchOptions& options = {});

// out[i] = log N_M(x_i; mu, Sigma) (eq. 6): log_normalizer - 1/2 (squared Mahalanobis distance).
void log_density_many(const Gaussian<Manifold>& gaussian, ConstMatrixRef points,
                      Eigen::Ref<Eigen::VectorXd> out, const BatchOptions& options = {});

// The quadratic form of eq. (6) on S^2 for a Gaussian given only by what it needs: out[i] =
// offset + factor * v_i^T P v_i with v_i = Log_mu(x_i) = Log_e(R^T x_i) (eq. 2), R = R_e^mu and
// P = Sigma^-1 as given (e.g. a renderer's single-precision copy of a Gaussian, promoted back to
// double). Every point is checked as Sphere2::log checks its argument; a point at the cut locus
// raises Sphere2::log_e's DomainError, prefixed with the operation and the point's index.
void s2_quadratic_form_many(const Eigen::Matrix3d& rotation, const Eigen::Matrix2d& precision,
                            double offset, double factor,
                            std::span<const Eigen::Vector3d> points, std::span<double> out,
                            const BatchOptions& options = {});

}  // namespace riemlab
