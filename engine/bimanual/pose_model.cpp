#include "engine/bimanual/pose_model.hpp"

#include <string>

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
    : conditioner_(joint, options) {}

Estimate<S3> RightOrientationModel::condition(const R3::Point& x_left, const S3::Point& q_left,
                                              const R3::Point& x_right) const {
  Input::Point in;
  in << x_left, q_left, x_right;
  return conditioner_(in);
}

Estimate<S3> RightOrientationModel::condition(const Pose& pose) const {
  return conditioner_(Input::Point(pose.head<Input::kAmbientDim>()));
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
