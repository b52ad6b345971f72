#include "app/gui/covariance_2d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::gui {

EllipseParameters ellipse_of(const Eigen::Matrix2d& covariance) {
  const SymmetricEigen<2> eig = symmetric_eigen<2>(0.5 * (covariance + covariance.transpose()));
  const Eigen::Vector2d values = eig.values;  // ascending
  const Eigen::Vector2d axis = eig.vectors.col(1);
  EllipseParameters e;
  e.sigma1 = std::sqrt(std::max(values[1], 0.0));
  e.sigma2 = std::sqrt(std::max(values[0], 0.0));
  double angle = std::atan2(axis.y(), axis.x()) * 180.0 / std::numbers::pi;
  if (angle <= -90.0) angle += 180.0;
  if (angle > 90.0) angle -= 180.0;
  e.angle_deg = angle;
  return e;
}

Eigen::Matrix2d covariance_of(const EllipseParameters& e) {
  const double s1 = std::max(std::abs(e.sigma1), kMinStdDev);
  const double s2 = std::max(std::abs(e.sigma2), kMinStdDev);
  const double a = e.angle_deg * std::numbers::pi / 180.0;
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const Eigen::Matrix2d c = r * Eigen::Vector2d(s1 * s1, s2 * s2).asDiagonal() * r.transpose();
  return 0.5 * (c + c.transpose());
}

bool needs_clamping(const EllipseParameters& e) {
  return !(std::abs(e.sigma1) >= kMinStdDev) || !(std::abs(e.sigma2) >= kMinStdDev);
}

}  // namespace riemlab::gui
