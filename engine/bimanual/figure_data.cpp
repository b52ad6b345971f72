#include "engine/bimanual/figure_data.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/errors.hpp"

namespace riemlab::bimanual {

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(),  //
      a.z(), 0, -a.x(),   //
      -a.y(), a.x(), 0;
  return m;
}

template <std::size_t Position, std::size_t Orientation>
HandSummary hand(const Gaussian<Bimanual>& model) {
  constexpr int p = Bimanual::kTangentOffset[Position];
  constexpr int o = Bimanual::kTangentOffset[Orientation];
  HandSummary h;
  h.mean_position = Bimanual::point<Position>(model.mean());
  h.position_covariance = model.covariance().block<3, 3>(p, p);
  h.mean_orientation = Bimanual::point<Orientation>(model.mean());
  h.axes = rotation_matrix(h.mean_orientation);
  h.orientation_covariance = model.covariance().block<3, 3>(o, o);
  for (int k = 0; k < 3; ++k)
    h.axis_tip_covariances[k] = axis_tip_covariance(h.mean_orientation, h.orientation_covariance, k);
  return h;
}

}  // namespace

Eigen::Matrix3d rotation_matrix(const S3::Point& q) {
  S3::check_point(q, "rotation_matrix: quaternion");
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

Eigen::Matrix3d axis_tip_covariance(const S3::Point& q, const Eigen::Matrix3d& sigma, int k,
                                    double length) {
  if (k < 0 || k > 2) throw DimensionError("axis_tip_covariance: axis " + std::to_string(k) +
                                           " is not 0, 1 or 2");
  const Eigen::Matrix3d jacobian =
      -2.0 * length * rotation_matrix(q) * cross_matrix(Eigen::Vector3d::Unit(k));
  return jacobian * sigma * jacobian.transpose();
}

Matrix12 correlation_matrix(const Matrix12& covariance) {
  const Eigen::Matrix<double, 12, 1> variance = covariance.diagonal();
  for (int i = 0; i < 12; ++i)
    if (!(variance[i] > 0.0))
      throw CovarianceError("correlation_matrix: variance " + std::to_string(i) + " is " +
                            format(variance[i]) + " (must be > 0)");
  const Eigen::Matrix<double, 12, 1> inv_sd = variance.cwiseSqrt().cwiseInverse();
  Matrix12 rho = inv_sd.asDiagonal() * covariance * inv_sd.asDiagonal();
  rho.diagonal().setOnes();
  return rho;
}

PoseModelSummary summarize_pose_model(const Gaussian<Bimanual>& model) {
  PoseModelSummary s;
  s.left = hand<kLeftPosition, kLeftOrientation>(model);
  s.right = hand<kRightPosition, kRightOrientation>(model);
  s.covariance = model.covariance();
  s.correlation = correlation_matrix(model.covariance());
  for (std::size_t f = 0; f < Bimanual::kFactors; ++f)
    s.blocks.push_back({factor_names()[f], Bimanual::kTangentOffset[f],
                        Bimanual::kTangentOffset[f + 1] - Bimanual::kTangentOffset[f]});
  // The conditional mean uses Sigma_OI (and Sigma_II): omega_R against the three inputs.
  const int out = Bimanual::kTangentOffset[kRightOrientation];
  const int inputs = out;  // x_L, omega_L, x_R occupy rows/columns [0, out)
  s.reproduction_blocks.push_back({"omega_R | x_L, omega_L, x_R", out, 3, 0, inputs});
  s.reproduction_blocks.push_back({"x_L, omega_L, x_R | omega_R", 0, inputs, out, 3});
  return s;
}

Reproduction reproduce(const RightOrientationModel& model, const Demonstration& demo) {
  if (demo.time.size() != demo.poses.size())
    throw DimensionError("reproduce: demo " + std::to_string(demo.id) + " has " +
                         std::to_string(demo.time.size()) + " times for " +
                         std::to_string(demo.poses.size()) + " poses");
  Reproduction r;
  r.demonstration_id = demo.id;
  r.time = demo.time;
  r.demonstrated = demo.poses;
  for (const Pose& pose : demo.poses) {
    const Estimate<S3> q_hat = model.condition(pose);
    Pose reproduced = pose;
    Bimanual::point<kRightOrientation>(reproduced) = q_hat.gaussian.mean();
    r.reproduced.push_back(reproduced);
    r.right_orientation_covariance.push_back(q_hat.gaussian.covariance());
    r.rotation_error.push_back(S3::log(q_hat.gaussian.mean(), right_orientation(pose)).norm());
    r.condition_reports.push_back(q_hat.report);
  }
  return r;
}

}  // namespace riemlab::bimanual
