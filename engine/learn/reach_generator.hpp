// Synthetic demonstrations on R1 x R3 x S3 (time, a hand's position in metres, its orientation
// as a unit quaternion w first): a reach from a start pose to an end pose that differ from one
// demonstration to the next, with the frames of reference at both ends (Sec. III-D). The data set
// riemlab ships, assets/demos/reach.csv and reach_frames.json, is this generator's output with
// its default options (`riemlab demo-data` writes it again).
//
// Demonstration d (t in [0, 1], s(t) = 10 t^3 - 15 t^4 + 6 t^5 the minimum-jerk profile):
//   position     p(t) the cubic Hermite curve from p0 to p1 at s(t), leaving along the hand's x
//                axis R(q0) (bump, 0, 0) and arriving along R(q1) (bump, 0, 0);
//   orientation  q(t) = slerp(q0, q1, s(t)) * Exp_e(wobble sin(2 pi t) axis)   (eq. 1 on S^3);
// both with Gaussian noise (positions in metres, orientations in tangent units at q(t)). p0, p1
// and q0 are drawn around nominal poses; q1 = q0 Exp_e(turn + noise): the hand turns by about the
// same rotation relative to its start, the skill both frames see. A few samples are written with the quaternion negated
// (-q is the same rotation: sensors log either), which the reader makes continuous again.
// Frames: start A = diag(1, R(q0), I3), b = (0, p0, q0); end A = diag(1, R(q1), I3),
// b = (0, p1, q1): positions seen in a frame are rotated into it, orientations composed with it.
#pragma once

#include <cstdint>

#include "engine/learn/demonstrations.hpp"
#include "engine/learn/fit.hpp"

namespace riemlab::learn {

struct ReachOptions {
  int demonstrations = 8;
  int samples = 100;                  // per demonstration
  std::uint64_t seed = 20261221;
  double start_spread = 0.05;         // metres around the nominal start
  double end_spread = 0.05;           // metres around the nominal end
  double turn_spread = 0.2;           // tangent units (half radians) around the nominal start
  double end_turn_spread = 0.06;      // tangent units around the turn relative to the start
  double bump = 0.4;                  // metres per unit s: the path's speed along the hand's x axis
                                      // at its ends (the Hermite tangents)
  double wobble = 0.05;               // tangent units
  double position_noise = 0.002;      // metres
  double orientation_noise = 0.01;    // tangent units
  double flipped = 0.05;              // the share of samples written with -q
};

struct Reach {
  DemonstrationSet demos;      // on R1xR3xS3, columns t, x, y, z, qw, qx, qy, qz
  DemonstrationFrames frames;  // [demo][start, end]
  int flipped = 0;             // samples written with -q
};

// Deterministic: a function of the options alone (the seed included). Throws Error for options
// out of range (1 to 1000 demonstrations, 2 to 10,000 samples each).
Reach make_reach(const ReachOptions& options = {});

// The frames of a reach from (p0, q0) to (p1, q1) (as above): the situation a user gives to
// reproduce the skill somewhere new.
std::vector<TaskParameters<Manifold>> reach_frames(const Eigen::Vector3d& p0,
                                                   const Eigen::Vector4d& q0,
                                                   const Eigen::Vector3d& p1,
                                                   const Eigen::Vector4d& q1);

}  // namespace riemlab::learn
