// Synthetic bimanual pouring demonstrations with the structure of the paper's Sec. IV.
//
// The paper's Baxter recordings are not public. This generator produces data with the structure
// the paper describes, from a small kinematic model of what the two demonstrators do (the
// derivation and the reasons for each term are in docs/bimanual.md):
//
// Frames and units. Robot base frame: x forward, y to the robot's left, z up; metres, radians,
// seconds. A hand's orientation is the rotation from its own frame (axes x1, x2, x3) to the base.
// Both hands' rest frame R0 has x1 pointing down, x2 to the left and x3 forward (R0 = Ry(pi/2)).
//
// Locations. 6 pouring locations c_k on a 3 x 2 grid in front of the robot: depth x in
// {0.65, 0.80}, lateral y in {0.20, 0, -0.20}, height z = 0.10; k = 3 * row + column.
// Each location has `demonstrations_per_location` demonstrations (3 in the paper: 18 in all).
//
// Motion (one demonstration, u = t / duration in [0, 1]). Two users, each moving one arm, so each
// arm follows its own time warp phi(u) = u + a sin(pi u) / pi (monotone for |a| < 1; a is drawn
// per demonstration and per arm), and the right user's tilting follows a third warp close to the
// right arm's. The approach profile s(phi) rises smoothly from 0 to 1 on [0.05, 0.40] (adduction),
// holds, and returns to 0 on [0.60, 0.95] (abduction). With w = c_y / 0.2 (+-1 at the outer
// locations, 0 in the middle),
//   x_L = c_k + (0, +d(s), h_side w^2) + delta_L,   x_R = c_k + (0, -d(s), h0 + h_side w^2 + h_lift s) + delta_R,
// d(s) = d_out - (d_out - d_in) s the half gap between the hands, delta_* a per-demonstration
// placement offset: the bowl is held higher at the outer locations, and the bottle above it.
// The left hand holds the bowl level, turned towards the left demonstrator, who stands beside the
// robot at x = x_p: q_L = Rz(psi_L) R0 E_L, psi_L = psi_L0 + a per-demonstration offset,
// psi_L0 = atan2(c_y, c_x - x_p) (a curved function of the location); E_L is only the sensor's
// noise about x2 and x3: the demonstrators kept the bowl level, so the left hand's rotations about
// x2 and x3 correlate with nothing (Fig. 8b). The right hand holds the bottle, aims its x3 axis
// across the pouring direction and tilts about x3 by theta:
//   q_R = Rz(psi_R) R0 Rx3(theta),  psi_R = beta + k_yaw psi_L0 + k_sy w^2 + offset,
// beta the heading from the right hand to the left hand minus pi/2 (x3 across the stream),
//   theta = theta_max p(phi_T),  p a tilt profile rising on [0.25, 0.45], falling on [0.55, 0.75],
//   theta_max = theta_0 + k_gap (gap - gap_0) + k_side y_R + k_bowl psi_L0 + offset,
// gap = |x_L - x_R| horizontal at the pour. So the right orientation depends on the right position
// and on the left pose, and on the location through curved functions of it (w^2, psi_L0): across
// the six locations it is not linear in the location. A Gaussian fitted to demonstrations at five
// locations, or at all six, captures it; one fitted where a whole lateral column of the workspace
// is missing (the cross-validation's splits whose validation locations are absent from training)
// extrapolates the curve linearly and misses it by several times the usual error (Sec. IV's far
// outliers; docs/bimanual.md). Every sample then gets white sensor noise on positions (and the
// bowl's height wavers a little more, as a hand holds it), and small rotations on both
// orientations. Quaternions are written w first, with w >= 0.
//
// Determinism: one std::mt19937_64 seeded with `seed`, normal draws through
// std::normal_distribution (deterministic for a fixed seed with libstdc++), drawn in a fixed
// order (per demonstration: offsets and warps, then per sample: noise).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/bimanual/bimanual.hpp"

namespace riemlab::bimanual {

// The parameters of the model above; the defaults are the values behind assets/bimanual/.
struct PouringModel {
  // Workspace.
  std::vector<double> location_depths = {0.65, 0.80};          // x of the grid rows
  std::vector<double> location_laterals = {0.20, 0.0, -0.20};  // y of the grid columns
  double location_height = 0.10;                               // z of every location
  // Motion.
  double duration = 10.0;       // seconds per demonstration
  double half_gap_out = 0.28;   // d_out: half distance between the hands at rest
  double half_gap_in = 0.10;    // d_in: half distance at the pour
  double right_height = 0.05;   // h0: the bottle starts this much above the bowl
  double right_lift = 0.08;     // h_lift: and is lifted by this much over the bowl's rim
  double bowl_side_height = 0.11;  // h_side: the bowl held this much higher at the outer
                                   // locations (|c_y| = lateral_scale), quadratic in c_y
  double lateral_scale = 0.20;     // the c_y of the outer locations
  // Orientations.
  double bowl_yaw_gain = 1.0;     // psi_L0 = gain * atan2(c_y, c_x - x_p)
  double bowl_pivot_x = 0.35;     // x_p: where the left demonstrator stands (m)
  double right_yaw_gain = 0.5;    // k_yaw: the bottle's yaw follows the location's bowl yaw psi_L0
  double tilt_0 = 1.2;            // theta_0 (rad): tilt at the reference gap, y = 0, psi_L = 0
  double tilt_gap_gain = 3.0;     // k_gap (rad/m): a wider gap needs a steeper tilt
  double tilt_side_gain = 1.0;    // k_side (rad/m): pouring across the body (y > 0) the
                                  // bottle is held further out and tipped further
  double tilt_bowl_gain = 0.0;    // k_bowl: a bowl turned towards the bottle needs more tilt
  double side_yaw = 0.3;          // k_sy (rad): the bottle turned by this much more at the sides
  double reference_gap = 0.20;    // gap_0 (m)
  // Variability between demonstrations (standard deviations).
  double placement_sd = 0.005;    // delta_L, delta_R (m, per axis)
  double warp_sd = 0.20;          // a, per arm (two users)
  double tilt_warp_sd = 0.08;     // tilt warp around the right arm's
  double bowl_yaw_sd = 0.02;      // rad
  double bowl_tilt_sd = 0.0;      // rad, about x2 and x3 of the left hand (held level)
  double right_yaw_sd = 0.05;     // rad
  double tilt_amplitude_sd = 0.06;  // rad
  // Sensor noise per sample (standard deviations).
  double position_noise_sd = 0.002;     // m, per axis
  double bowl_height_noise_sd = 0.01;   // m: the bowl's height wavers by this much more
  double rotation_noise_sd = 0.01;      // rad, per axis, right hand and left yaw
  double bowl_rotation_noise_sd = 0.003;  // rad, left hand about x2 and x3
};

struct PouringGeneratorOptions {
  std::uint64_t seed = 20170412;
  int demonstrations_per_location = 3;
  int samples_per_demonstration = 100;
  PouringModel model{};
};

// The demonstrations, ids 0, 1, ... in order of location then repetition. Throws Error for
// options that make no sense (fewer than 2 samples, no location, a non-positive duration).
std::vector<Demonstration> generate_pouring_demonstrations(
    const PouringGeneratorOptions& options = {});

// One demonstration at any pouring location `centre` (m, base frame), e.g. one outside the
// demonstrated area, drawn by the same model from its own seed (options.seed is not used), with
// the given id and location number.
Demonstration generate_pouring_demonstration_at(const Eigen::Vector3d& centre, std::uint64_t seed,
                                                int id = 0, int location = -1,
                                                const PouringGeneratorOptions& options = {});

}  // namespace riemlab::bimanual
