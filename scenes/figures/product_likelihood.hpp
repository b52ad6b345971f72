// The true log-likelihood of a product of Gaussians on S^2 (eq. 12), as Fig. 3 evaluates it
// (fig_product.cpp): at one point, and at many points at once by the engine's batch kernel, on
// the figure's grid and at its samples, whose points are made once (the explorer rebuilds the
// figure at every step of a drag). Internal to the figures.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "scenes/figures/sphere_contours.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab::figures::detail {

// The true log-likelihood, and a very low value (-1e30) at the antipode of a mean (no logarithm
// there).
double true_log_likelihood(const std::vector<Gaussian<S2>>& gs, const Eigen::Vector3d& x);

// The true log-likelihood at every point, bit for bit the point-by-point values; -infinity at a
// point at the antipode of a mean.
std::vector<double> true_log_likelihood_many(const std::vector<Gaussian<S2>>& gs,
                                             std::span<const Eigen::Vector3d> points);
// The same at sample_points(). Here and in true_grid each Gaussian's term is kept (the last few,
// per thread), so that a rebuild after one mean moved evaluates only that Gaussian again.
std::vector<double> true_log_likelihood_at_samples(const std::vector<Gaussian<S2>>& gs);

// The points of the true log-likelihood's grid (240 x 480) and of its samples (for the colour
// range), normalised in double; made once.
const std::vector<Eigen::Vector3d>& true_grid_points();
const std::vector<Eigen::Vector3d>& sample_points();

// The true log-likelihood on that grid, evaluated once for all its contours; a point without a
// value gets true_log_likelihood's -1e30.
SphereGrid true_grid(const std::vector<Gaussian<S2>>& gs);

}  // namespace riemlab::figures::detail
