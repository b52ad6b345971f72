// The bimanual task model of Sec. IV: one Gaussian on B = R^3 x S^3 x R^3 x S^3 (the MLE of the
// demonstrations' poses, eq. 7), and the right hand's orientation conditioned on the rest,
// P(q_R | x_R, q_L, x_L) (eqs. 16-18), whose mean is the reproduction's right orientation.
#pragma once

#include <span>
#include <vector>

#include "engine/bimanual/bimanual.hpp"
#include "engine/typed/condition.hpp"
#include "engine/typed/mle.hpp"

namespace riemlab::bimanual {

// The MLE Gaussian of every pose of the given demonstrations. Throws DataError for no poses and
// CovarianceError for degenerate data (use options.regularization).
Estimate<Bimanual> fit_pose_model(std::span<const Demonstration> demos,
                                  const MleOptions<Bimanual>& options = {});
Estimate<Bimanual> fit_pose_model(std::span<const Demonstration* const> demos,
                                  const MleOptions<Bimanual>& options = {});

// P(q_R | x_L, q_L, x_R) of a joint Gaussian on B, prepared once for many inputs.
//
// This is Table II row 3 (eqs. 16-18) on B, written out for its structure. The transport on B is
// block diagonal and orthogonal, R = diag(I, R_qL, I, R_qR) (R_qL: mu_qL -> q_L, fixed by the
// input; R_qR: mu_qR -> the current output estimate), so the step
//   Delta = Log_xO(mu_O) + (Lambda||_OO)^-1 Lambda||_OI Log_xI(mu_I),  Lambda|| = R Lambda R^T,
// reduces to Delta = Log_xO(mu_O) + R_qR K R_I^T Log_xI(mu_I), K = Lambda_OO^-1 Lambda_OI
// computed once, and Sigma_O|I = R_qR Lambda_OO^-1 R_qR^T: 3x3 and 3x9 algebra per step instead
// of 12x12 products. Without transport (options.parallel_transport = false) R = I. The results
// equal the generic Conditioner<Bimanual, 0, 1, 2> (tests/bimanual/test_pose_model.cpp).
class RightOrientationModel {
 public:
  using Input = Product<R3, S3, R3>;  // (x_L, q_L, x_R): the first 10 numbers of a pose

  explicit RightOrientationModel(const Gaussian<Bimanual>& joint,
                                 const ConditionOptions& options = {});

  const Gaussian<Bimanual>& joint() const { return joint_; }

  // The conditional Gaussian on S^3 (mean: the estimated right orientation) with its
  // Gauss-Newton report. Throws DomainError for a non-unit q_left or a non-finite position,
  // ConvergenceError as the engine's conditioning does.
  Estimate<S3> condition(const R3::Point& x_left, const S3::Point& q_left,
                         const R3::Point& x_right) const;
  // The same from a pose, whose right orientation is ignored.
  Estimate<S3> condition(const Pose& pose) const;

  // ||Log_{q_hat}(q_R)||: the rotation error of the estimate for the pose's right orientation.
  double rotation_error(const Pose& pose) const;

 private:
  Gaussian<Bimanual> joint_;
  ConditionOptions options_;
  Eigen::Matrix<double, 3, 9> gain_;  // K = Lambda_OO^-1 Lambda_OI
  Eigen::Matrix3d output_covariance_; // Lambda_OO^-1: Sigma_O|I in T_muO
};

// (1/N) sum_i ||Log_{q_hat_i}(q_i)|| over every sample of the demonstrations (Sec. IV).
double mean_rotation_error(const RightOrientationModel& model,
                           std::span<const Demonstration* const> demos);

}  // namespace riemlab::bimanual
