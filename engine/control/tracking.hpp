// Tracking a reference distribution on a manifold: a batch LQR for a double integrator in tangent
// space, re-linearised around its own trajectory until it converges (Calinon, "Gaussians on
// Riemannian manifolds: applications for robot learning and adaptive control", IEEE RAM 2020;
// docs/control.md). The reference is a sequence of Gaussians N(mu_t, Sigma_t), GMR's output over
// time, say; the result is a smooth trajectory on the manifold that starts at the start point and
// approaches each mean as its precision demands, rather than the sequence of means.
//
// State at step t: a point x_t and a velocity v_t in T_{x_t}; control u_t (an acceleration in
// T_{x_t}). Dynamics (the double integrator, A = [[I, dt I], [0, I]], B = [[dt^2/2 I], [dt I]],
// moved along the manifold):
//   x_{t+1} = Exp_{x_t}(dt v_t + dt^2/2 u_t),   v_{t+1} = R_t (v_t + dt u_t),
// R_t the parallel transport x_t -> x_{t+1} (eqs. 3-4). Cost, over t = 0..T-1 (x_0 the start):
//   sum_t e_t^T Q_t e_t + sum_t u_t^T (r I) u_t,   e_t = Log_{x_t}(mu_t),
//   Q_t = blockdiag(R Sigma_t^-1 R^T, 0)   (position targets; R = transport mu_t -> x_t),
// plus, when velocity targets are given, (v_t - w_t)^T (q_v I) (v_t - w_t). Each iteration (Gauss-
// Newton on the controls, as Table II's operations are on points) linearises around the current
// trajectory, deviations moving with the transports R_t, solves the stacked least squares
//   du = (Su^T Q Su + R)^-1 (Su^T Q e - R u)   (on R^d: u = (Su^T Q Su + R)^-1 Su^T Q (mu - Sx x0)),
// and rolls the controls out exactly (a step that would raise the cost by more than a tenth is
// halved); it stops when the step is below the tolerance.
#pragma once

#include <optional>
#include <vector>

#include "engine/gaussian/gauss_newton.hpp"

namespace riemlab {

// The stacked problem has horizon x dim unknowns; at most this many (its normal matrix is their
// square in doubles: 72 MB at the limit).
inline constexpr long long kMaxTrackingUnknowns = 3000;

struct TrackingOptions {
  double dt = 0.01;             // the time step, > 0
  double control_cost = 1e-3;   // r: R = r I, > 0
  // Precisions transported from each mean to where they are used (eq. 18's Lambda||); false
  // uses Sigma_t^-1 as it is, for comparison (the s2_tracking figure shows both).
  bool transport_precisions = true;
  GaussNewtonOptions gauss_newton{1e-10, 50, true};  // the re-linearisation loop
};

struct TrackingReference {
  std::vector<Eigen::VectorXd> means;        // T points of the manifold
  std::vector<Eigen::MatrixXd> covariances;  // T covariances, each in the tangent space at its mean
  // Optional velocity targets w_t (in T_{mu_t}, transported to x_t) with precision q_v I.
  std::vector<Eigen::VectorXd> velocities;
  double velocity_precision = 0.0;
};

struct TrackingResult {
  Eigen::MatrixXd states;      // ambient x T: x_0 (the start) ... x_{T-1}
  Eigen::MatrixXd velocities;  // dim x T: v_t in the tangent basis at x_t (eq. 5)
  Eigen::MatrixXd controls;    // dim x (T - 1): u_t at x_t
  double cost = 0.0;           // of the returned trajectory
  ConvergenceReport report;    // |du| of every iteration (the step taken)
};

// The batch LQR over the whole reference, from `start` (and `start_velocity` in T_start, zero by
// default). Throws DimensionError (sizes), DataError (fewer than 2 steps, too many unknowns),
// Error (options), DomainError (points off the manifold), CovarianceError, ConvergenceError.
TrackingResult track(const Manifold& m, ConstVectorRef start, const TrackingReference& reference,
                     const TrackingOptions& options = {},
                     const std::optional<Eigen::VectorXd>& start_velocity = {});

// Receding horizon (model predictive control): at every step the batch LQR over the next
// `horizon` steps of the reference from the current state, one command applied, the state rolled
// forward. The result's report holds the iterations of every step's solve, one entry each.
TrackingResult track_receding(const Manifold& m, ConstVectorRef start,
                              const TrackingReference& reference, int horizon,
                              const TrackingOptions& options = {});

}  // namespace riemlab
