// The toy example of the paper's Sec. IV (Fig. 5), generated deterministically.
//
// Four point-to-point demonstrations on R x S^2 (time first: a point is (t, x, y, z)), each seen
// from two frames of reference: a start frame at the demonstration's first point and an end frame
// at its last point. A frame's task parameters (eqs. 26-27) are A = diag(1, R(theta)), a rotation
// of the tangent plane at e (time unchanged) that turns the local first axis along the direction
// of travel (at the start: towards the end point; at the end: the arrival direction), and
// b = (0, origin). In each frame the demonstrations expressed locally, x_local =
// Exp_e(A^-1 Log_b(x)), are encoded by a K = 3 GMM (EM from the time-based initialisation). To
// reproduce, both frames are moved to a new start and a new end point, each GMM is moved with its
// frame (26-27), GMR in each frame gives a 'tube' of Gaussians P_j(x | t), and their product at
// every time step is the reproduction (Fig. 5c, yellow).
//
// Everything is a function of ToyExampleOptions (the seed included): two calls give the same
// numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/typed/em.hpp"
#include "engine/typed/gmm.hpp"
#include "engine/typed/task_parameters.hpp"
#include "engine/typed/tpgmm.hpp"

namespace riemlab::toy {

using TimeSphere = Product<R1, S2>;  // (t, x, y, z); tangent (dt, v1, v2)
using Point = TimeSphere::Point;
using Model = TpGmm<TimeSphere, 0>;  // input: time (factor 0); output: S2

struct ToyExampleOptions {
  int demonstrations = 4;
  int points_per_demonstration = 100;
  int components = 3;
  double duration = 2.0;  // t in [0, duration]
  std::uint32_t seed = 3;
  // The demonstrations start near nominal_start and end near nominal_end (S2 points).
  S2::Point nominal_start = S2::exp_e(S2::Tangent(-0.55, -0.35));
  S2::Point nominal_end = S2::exp_e(S2::Tangent(0.50, 0.45));
  double endpoint_spread = 0.15;  // radians: how far each demonstration's ends are from nominal
  double bump = 0.35;             // sideways bulge of the path, as a fraction of its length
  double timing_variation = 0.1;  // how much the demonstrations' speed profiles differ
  // The new situation: start and end frames moved here.
  S2::Point new_start = S2::exp_e(S2::Tangent(-0.2, 0.7));
  S2::Point new_end = S2::exp_e(S2::Tangent(0.75, -0.1));
  int reproduction_steps = 100;
  // EM: tolerance 1e-5, <= 100 steps, and a floor of 1e-6 under the covariances' eigenvalues.
  // (Shrinkage 1e-3, the engine's default, makes EM on these strongly correlated, curve-like
  // data stop early at a decreasing step, see em.hpp.)
  EmOptions em = [] {
    EmOptions o;
    o.regularization = Regularization::min_eigenvalue(1e-6);
    return o;
  }();
  TpGmmOptions reproduction{};  // GMR and product loops
};

struct ToyExample {
  std::vector<std::vector<Point>> demonstrations;                   // [demo][n], global
  std::vector<std::vector<TaskParameters<TimeSphere>>> demo_frames;   // [demo][frame: start, end]
  std::vector<std::vector<Point>> local_data;                       // [frame][demo * n + n]
  std::vector<Gmm<TimeSphere>> local_models;                          // [frame], K components each
  std::vector<EmReport> em_reports;                                 // [frame]
  std::vector<TaskParameters<TimeSphere>> new_frames;                 // [frame: start, end]
  std::vector<double> times;                                        // the reproduction's steps
  Model::Reproduction reproduction;  // global_models [frame], frame_gmr [frame][step] (the
                                     // tubes), product [step] (the reproduction)
};

// The frame at `origin` whose first local axis points along `direction` (a tangent vector at
// origin, in its basis R_e^origin B2): A = diag(1, rotation by atan2(d2, d1)), b = (0, origin).
TaskParameters<TimeSphere> frame_at(const S2::Point& origin, const S2::Tangent& direction);

// The start frame (at `start`, facing `end`) and the end frame (at `end`, facing away from
// `start`, i.e. along the arrival direction) of a point-to-point movement.
std::vector<TaskParameters<TimeSphere>> start_and_end_frames(const S2::Point& start,
                                                           const S2::Point& end);

// The whole example: learn_toy_example, then reproduce_toy_example.
ToyExample make_toy_example(const ToyExampleOptions& options = {});

// Its two halves. learn: the demonstrations, the local data and a GMM per frame (EM), from every
// option but new_start, new_end and reproduction_steps. reproduce: the frames moved to new_start
// and new_end and the TP-GMM reproduction, from those three (and the models in `toy`). Moving the
// frames (as the explorer does while dragging) needs only the second.
ToyExample learn_toy_example(const ToyExampleOptions& options);
void reproduce_toy_example(ToyExample& toy, const ToyExampleOptions& options);

}  // namespace riemlab::toy
