// A covariance on the tangent plane of S^2 (2 x 2, in the basis R_e^mu B2) as an ellipse: two
// standard deviations and the angle of the first axis from the first basis vector. The form the
// panel edits, so that every edit is symmetric positive definite; standard deviations below
// kMinStdDev are clamped to it (a zero variance has no Gaussian).
#pragma once

#include <Eigen/Core>

namespace riemlab::gui {

inline constexpr double kMinStdDev = 1e-3;  // radians

struct EllipseParameters {
  double sigma1 = 0.1;     // standard deviation along the first axis
  double sigma2 = 0.1;     // along the second
  double angle_deg = 0.0;  // first axis from the basis' first vector, counter-clockwise
};

// sigma1 >= sigma2, angle in (-90, 90]. The covariance must be symmetric positive semi-definite.
EllipseParameters ellipse_of(const Eigen::Matrix2d& covariance);

// R(angle) diag(sigma1^2, sigma2^2) R(angle)^T, with the sigmas clamped to >= kMinStdDev.
Eigen::Matrix2d covariance_of(const EllipseParameters& ellipse);

// True if a sigma of `ellipse` is below kMinStdDev (covariance_of clamps it).
bool needs_clamping(const EllipseParameters& ellipse);

}  // namespace riemlab::gui
