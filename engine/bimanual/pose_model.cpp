#include "engine/bimanual/pose_model.hpp"

#include <string>
#include <string_view>

#include "engine/linalg/cholesky.hpp"

namespace riemlab::bimanual {

namespace {

Estimate<Bimanual> fit(std::span<const Demonstration* const> demos,
                       const MleOptions<Bimanual>& options) {
  std::size_t total = 0;
  for (const Demonstration* d : demos) total += d->poses.size();
  std::vector<Pose> points;
  points.reserve(total);
  for (const Demonstration* d : demos) points.insert(points.end(), d->poses.begin(), d->poses.end());
  if (points.empty()) throw DataError("fit_pose_model: the demonstrations hold no poses");
  return mle<Bimanual>(std::span<const Pose>(points), {}, options);
}

}  // namespace

Estimate<Bimanual> fit_pose_model(std::span<const Demonstration> demos,
                                  const MleOptions<Bimanual>& options) {
  std::vector<const Demonstration*> pointers;
  pointers.reserve(demos.size());
  for (const Demonstration& d : demos) pointers.push_back(&d);
  return fit(pointers, options);
}

Estimate<Bimanual> fit_pose_model(std::span<const Demonstration* const> demos,
                                  const MleOptions<Bimanual>& options) {
  return fit(demos, options);
}

RightOrientationModel::RightOrientationModel(const Gaussian<Bimanual>& joint,
                                             const ConditionOptions& options)
    : joint_(joint), options_(options) {
  detail::check_options(options.gauss_newton, "condition");
  constexpr int o = Bimanual::kTangentOffset[kRightOrientation];  // 9: omega_R, the last block
  const Eigen::Matrix3d lambda_oo = joint.precision().block<3, 3>(o, o);
  const Eigen::Matrix<double, 3, 9> lambda_oi = joint.precision().block<3, 9>(o, 0);
  const Cholesky<3> cholesky(lambda_oo);
  gain_ = cholesky.solve(lambda_oi);
  output_covariance_ = cholesky.inverse();
  output_covariance_ = 0.5 * (output_covariance_ + output_covariance_.transpose()).eval();
}

Estimate<S3> RightOrientationModel::condition(const R3::Point& x_left, const S3::Point& q_left,
                                              const R3::Point& x_right) const {
  constexpr std::string_view op = "condition";
  R3::check_point(x_left, "condition: input x_L");
  S3::check_point(q_left, "condition: input q_L");
  R3::check_point(x_right, "condition: input x_R");
  const Pose& mu = joint_.mean();
  const S3::Point mu_out = right_orientation(mu);
  const S3::Point q_l = S3::project(q_left);

  // R_I^T Log_xI(mu_I): the input part of eps, moved back to T_muI (R_I^T = R_I^-1).
  Eigen::Matrix<double, 9, 1> eps_in;
  eps_in << R3::log(x_left, left_position(mu)), S3::log(q_l, left_orientation(mu)),
      R3::log(x_right, right_position(mu));
  if (options_.parallel_transport)
    eps_in.segment<3>(3) = S3::transport(left_orientation(mu), q_l).transpose() * eps_in.segment<3>(3);
  const Eigen::Vector3d pull = gain_ * eps_in;

  auto transport_to = [&](const S3::Point& x) {
    return options_.parallel_transport ? S3::transport(mu_out, x) : Eigen::Matrix3d::Identity();
  };
  S3::Point x = mu_out;
  ConvergenceReport report;
  for (;;) {
    const Eigen::Vector3d delta = S3::log(x, mu_out) + transport_to(x) * pull;
    x = S3::exp(x, delta);
    if (detail::record_step(report, delta.norm(), options_.gauss_newton, op)) break;
  }
  detail::finish(report, options_.gauss_newton, op);
  const Eigen::Matrix3d r = transport_to(x);
  const Eigen::Matrix3d sigma = r * output_covariance_ * r.transpose();
  return {Gaussian<S3>(x, 0.5 * (sigma + sigma.transpose())), std::move(report)};
}

Estimate<S3> RightOrientationModel::condition(const Pose& pose) const {
  return condition(left_position(pose), left_orientation(pose), right_position(pose));
}

double RightOrientationModel::rotation_error(const Pose& pose) const {
  const Estimate<S3> estimate = condition(pose);
  return S3::log(estimate.gaussian.mean(), right_orientation(pose)).norm();
}

double mean_rotation_error(const RightOrientationModel& model,
                           std::span<const Demonstration* const> demos) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const Demonstration* d : demos) {
    for (const Pose& pose : d->poses) sum += model.rotation_error(pose);
    n += d->poses.size();
  }
  if (n == 0) throw DataError("mean_rotation_error: the validation demonstrations hold no poses");
  return sum / static_cast<double>(n);
}

}  // namespace riemlab::bimanual
