// Synthetic reach demonstrations on R1 x R3 x S3 (reach_generator.hpp).
#include "engine/learn/reach_generator.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab::learn {
namespace {

using Quaternion = UnitQuaternion::Point;

// The rotation matrix of a unit quaternion (w, x, y, z).
Eigen::Matrix3d rotation_of(const Quaternion& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r;
}

double minimum_jerk(double t) { return t * t * t * (10.0 + t * (-15.0 + 6.0 * t)); }

TaskParameters<Manifold> frame_at(const Manifold& m, const Eigen::Vector3d& p,
                                  const Quaternion& q) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(7, 7);
  a.block<3, 3>(1, 1) = rotation_of(q);
  Eigen::VectorXd b(8);
  b << 0.0, p, q;
  return TaskParameters<Manifold>(m, a, b);
}

}  // namespace

std::vector<TaskParameters<Manifold>> reach_frames(const Eigen::Vector3d& p0,
                                                   const Eigen::Vector4d& q0,
                                                   const Eigen::Vector3d& p1,
                                                   const Eigen::Vector4d& q1) {
  const Manifold m = Manifold::parse("R1xR3xS3");
  return {frame_at(m, p0, q0), frame_at(m, p1, q1)};
}

Reach make_reach(const ReachOptions& o) {
  if (o.demonstrations < 1 || o.demonstrations > 1000 || o.samples < 2 || o.samples > 10000)
    throw Error("make_reach: needs 1 to 1000 demonstrations of 2 to 10000 samples (got " +
                std::to_string(o.demonstrations) + " of " + std::to_string(o.samples) + ")");
  const Manifold m = Manifold::parse("R1xR3xS3");
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  const auto noise3 = [&](double scale) {
    return Eigen::Vector3d(scale * normal(rng), scale * normal(rng), scale * normal(rng));
  };
  const Eigen::Vector3d start(0.40, -0.20, 0.10), end(0.55, 0.25, 0.30);
  const Quaternion start_turn = UnitQuaternion::exp_e(Eigen::Vector3d(0.0, 0.15, 0.0));
  const Eigen::Vector3d relative_turn(0.25, -0.1, 0.45);

  Reach out{{m, {"t", "x", "y", "z", "qw", "qx", "qy", "qz"}, {}, "generated"}, {}, 0};
  for (int d = 0; d < o.demonstrations; ++d) {
    const Eigen::Vector3d p0 = start + noise3(o.start_spread);
    const Eigen::Vector3d p1 = end + noise3(o.end_spread);
    // The hand turns by about the same rotation relative to where it starts (the skill), from a
    // start orientation that varies.
    const Quaternion q0 = UnitQuaternion::exp(start_turn, noise3(o.turn_spread));
    const Quaternion q1 =
        UnitQuaternion::multiply(q0, UnitQuaternion::exp_e(relative_turn + noise3(o.end_turn_spread)));
    // The path leaves along the hand's own x axis at the start and arrives along it at the end
    // (a cubic Hermite curve): near each end it is the same in that end's frame.
    const Eigen::Vector3d leave = rotation_of(q0) * Eigen::Vector3d(o.bump, 0.0, 0.0);
    const Eigen::Vector3d arrive = rotation_of(q1) * Eigen::Vector3d(o.bump, 0.0, 0.0);
    const Eigen::Vector3d turn = UnitQuaternion::log(q0, q1);
    const Eigen::Vector3d wobble_axis = Eigen::Vector3d(1, 1, 0).normalized();
    char label[16];  // (snprintf: GCC 12 warns -Wstringop-overflow falsely on "d" + to_string)
    std::snprintf(label, sizeof label, "d%d", d + 1);
    Demonstration demo{label, Eigen::MatrixXd(8, o.samples), {}};
    for (int i = 0; i < o.samples; ++i) {
      const double t = static_cast<double>(i) / (o.samples - 1);
      const double s = minimum_jerk(t);
      const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
      const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
      const Eigen::Vector3d p =
          h00 * p0 + h10 * leave + h01 * p1 + h11 * arrive + noise3(o.position_noise);
      const Quaternion path = UnitQuaternion::exp(q0, s * turn);
      const Quaternion shaped = UnitQuaternion::multiply(
          path, UnitQuaternion::exp_e(o.wobble * std::sin(2 * std::numbers::pi * t) * wobble_axis));
      Quaternion q = UnitQuaternion::exp(shaped, noise3(o.orientation_noise));
      if (uniform(rng) < o.flipped) {
        q = -q;
        ++out.flipped;
      }
      demo.points.col(i) << t, p, q;
    }
    out.demos.demos.push_back(std::move(demo));
    out.frames.push_back(reach_frames(p0, q0, p1, q1));
  }
  return out;
}

}  // namespace riemlab::learn
