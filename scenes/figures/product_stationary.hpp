// The stationary points of a product's true log-likelihood on S^2 (eq. 12), for Fig. 3
// (fig_product.cpp): what kind a point is (mode, saddle, minimum) by the Hessian's eigenvalues, a
// local maximum by gradient ascent, and the iterates of the product's Gauss-Newton (eqs. 13-15),
// which may end at a saddle rather than at a mode. Internal to the figures.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab::figures::detail {

// Hessian of the true log-likelihood at x in tangent coordinates (central differences of
// L(Exp_x(v))): both eigenvalues negative at a mode, of both signs at a saddle.
Eigen::Vector2d hessian_eigenvalues(const std::vector<Gaussian<S2>>& gs, const Eigen::Vector3d& x);

// "mode", "minimum" or "saddle", by the Hessian's eigenvalues.
std::string stationary_kind(const Eigen::Vector2d& eigenvalues);

// The Gauss-Newton iterates of the product from `start`, `start` first.
std::vector<Eigen::Vector3d> gauss_newton_path(const std::vector<Gaussian<S2>>& gs,
                                               const Eigen::Vector3d& start, const GaussNewtonOptions& gn);

// A local maximum of the true log-likelihood from `x`, by gradient ascent on the sphere.
Eigen::Vector3d ascend_true_log_likelihood(const std::vector<Gaussian<S2>>& gs, Eigen::Vector3d x);

}  // namespace riemlab::figures::detail
