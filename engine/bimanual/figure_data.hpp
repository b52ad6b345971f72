// The numbers behind the bimanual figures, for a renderer to draw (no drawing here):
//   Fig. 8a  the mean poses of the two hands: position means and 3x3 covariance blocks
//            (ellipsoids), mean orientations as frames, and at the tip of each frame axis the
//            covariance of that tip induced by the orientation's covariance (ellipses).
//   Fig. 8b  the 12x12 correlation matrix (footnote 3: rho_ij = Sigma_ij / (sigma_i sigma_j)),
//            its manifold blocks, and the blocks the reproduction uses, the correlations of
//            omega_R with x_L, omega_L, x_R.
//   Fig. 6   a demonstration and its reproduction (the right orientation replaced by the mean of
//            P(q_R | x_R, q_L, x_L) along the demonstration's other three trajectories).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/bimanual/bimanual.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/typed/gaussian.hpp"

namespace riemlab::bimanual {

using Matrix12 = Bimanual::Matrix;

// The rotation matrix of a unit quaternion (w first): its columns are the hand's axes x1, x2, x3
// in the base frame.
Eigen::Matrix3d rotation_matrix(const S3::Point& q);

// The covariance (base frame, 3x3, rank 2) of the tip of axis k (0, 1, 2) of length `length` of
// the frame q perturbed by Exp_q(w), w ~ N(0, sigma) in S^3 tangent coordinates. To first order
// Exp_q(w) is the body-frame rotation vector 2w, which moves the tip by
// -2 length R(q) [e_k]x w; so the covariance is 4 length^2 R [e_k]x sigma [e_k]x^T R^T. A small
// covariance about the axis itself does not move its tip (Sec. IV: the left hand's x1 axis).
Eigen::Matrix3d axis_tip_covariance(const S3::Point& q, const Eigen::Matrix3d& sigma, int k,
                                    double length = 1.0);

struct HandSummary {
  R3::Point mean_position;
  Eigen::Matrix3d position_covariance;      // m^2
  S3::Point mean_orientation;               // w first
  Eigen::Matrix3d axes;                     // rotation_matrix(mean_orientation)
  Eigen::Matrix3d orientation_covariance;   // in T_mu S^3 (half-angle units, rad^2)
  std::array<Eigen::Matrix3d, 3> axis_tip_covariances;  // for axes of unit length
};

struct MatrixBlock {
  std::string name;  // "x_L", "omega_L", "x_R", "omega_R"
  int offset = 0;    // first row/column in the 12x12 matrix
  int size = 0;
};

// A rectangle of the 12x12 matrix: rows [row, row + rows), columns [col, col + cols).
struct MatrixRectangle {
  std::string label;
  int row = 0, rows = 0, col = 0, cols = 0;
};

struct PoseModelSummary {
  HandSummary left, right;
  Matrix12 covariance;
  Matrix12 correlation;
  std::vector<MatrixBlock> blocks;                   // the four factors, in order
  std::vector<MatrixRectangle> reproduction_blocks;  // omega_R rows x inputs, and transposed
};

// The correlation matrix of a covariance (unit diagonal). Throws CovarianceError for a
// non-positive variance.
Matrix12 correlation_matrix(const Matrix12& covariance);

PoseModelSummary summarize_pose_model(const Gaussian<Bimanual>& model);

// A demonstration beside its reproduction (Fig. 6).
struct Reproduction {
  int demonstration_id = 0;
  std::vector<double> time;
  std::vector<Pose> demonstrated;                   // as recorded
  std::vector<Pose> reproduced;                     // right orientation = conditional mean
  std::vector<Eigen::Matrix3d> right_orientation_covariance;  // of the conditional, per sample
  std::vector<double> rotation_error;               // ||Log_{q_hat}(q_R)|| per sample
  std::vector<ConvergenceReport> condition_reports; // of each conditioning (eqs. 16-18)
};

Reproduction reproduce(const RightOrientationModel& model, const Demonstration& demo);

}  // namespace riemlab::bimanual
