// The bimanual task model of Sec. IV: one Gaussian on B = R^3 x S^3 x R^3 x S^3 (the MLE of the
// demonstrations' poses, eq. 7), and the right hand's orientation conditioned on the rest,
// P(q_R | x_R, q_L, x_L) (eqs. 16-18), whose mean is the reproduction's right orientation.
#pragma once

#include <span>
#include <vector>

#include "engine/bimanual/bimanual.hpp"
#include "engine/gaussian/condition.hpp"
#include "engine/gaussian/mle.hpp"

namespace riemlab::bimanual {

// The MLE Gaussian of every pose of the given demonstrations. Throws DataError for no poses and
// CovarianceError for degenerate data (use options.regularization).
Estimate<Bimanual> fit_pose_model(std::span<const Demonstration> demos,
                                  const MleOptions<Bimanual>& options = {});
Estimate<Bimanual> fit_pose_model(std::span<const Demonstration* const> demos,
                                  const MleOptions<Bimanual>& options = {});

// P(q_R | x_L, q_L, x_R) of a joint Gaussian on B, prepared once for many inputs.
class RightOrientationModel {
 public:
  using Input = Product<R3, S3, R3>;  // (x_L, q_L, x_R): the first 10 numbers of a pose

  explicit RightOrientationModel(const Gaussian<Bimanual>& joint,
                                 const ConditionOptions& options = {});

  const Gaussian<Bimanual>& joint() const { return conditioner_.joint(); }

  // The conditional Gaussian on S^3 (mean: the estimated right orientation) with its report.
  Estimate<S3> condition(const R3::Point& x_left, const S3::Point& q_left,
                         const R3::Point& x_right) const;
  // The same from a pose, whose right orientation is ignored.
  Estimate<S3> condition(const Pose& pose) const;

  // ||Log_{q_hat}(q_R)||: the rotation error of the estimate for the pose's right orientation.
  double rotation_error(const Pose& pose) const;

 private:
  Conditioner<Bimanual, kLeftPosition, kLeftOrientation, kRightPosition> conditioner_;
};

// (1/N) sum_i ||Log_{q_hat_i}(q_i)|| over every sample of the demonstrations (Sec. IV).
double mean_rotation_error(const RightOrientationModel& model,
                           std::span<const Demonstration* const> demos);

}  // namespace riemlab::bimanual
