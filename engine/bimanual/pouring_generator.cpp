#include "engine/bimanual/pouring_generator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "engine/errors.hpp"

namespace riemlab::bimanual {

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;

// 0 below lo, 1 above hi, the smoothstep x^2 (3 - 2x) in between.
double smooth_ramp(double x, double lo, double hi) {
  const double s = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// 0 -> 1 on [rise_lo, rise_hi], 1, then 1 -> 0 on [fall_lo, fall_hi].
double plateau(double x, double rise_lo, double rise_hi, double fall_lo, double fall_hi) {
  return smooth_ramp(x, rise_lo, rise_hi) * (1.0 - smooth_ramp(x, fall_lo, fall_hi));
}

// The adduction-abduction profile s(phi) and the tilt profile p(phi) of the header.
double approach_profile(double phi) { return plateau(phi, 0.05, 0.40, 0.60, 0.95); }
double tilt_profile(double phi) { return plateau(phi, 0.25, 0.45, 0.55, 0.75); }

// phi(u) = u + a sin(pi u) / pi: fixes 0 and 1, monotone for |a| < 1.
double warp(double u, double a) { return u + a * std::sin(kPi * u) / kPi; }

Quaterniond about(const Vector3d& axis, double angle) {
  return Quaterniond(Eigen::AngleAxisd(angle, axis));
}

// The rotation of rotation vector r (axis r/|r|, angle |r|).
Quaterniond rotation_vector(const Vector3d& r) {
  const S3::Point q = S3::exp_e(0.5 * r);
  return Quaterniond(q[0], q[1], q[2], q[3]);
}

S3::Point w_first_positive(const Quaterniond& q) {
  const Quaterniond n = q.normalized();
  const double sign = n.w() < 0.0 ? -1.0 : 1.0;
  return sign * S3::Point(n.w(), n.x(), n.y(), n.z());
}

class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()(double sd) { return sd * unit_(rng_); }
  Vector3d vector(double sd) {
    // Three draws in order x, y, z (not through an initializer whose order is unspecified).
    const double x = (*this)(sd);
    const double y = (*this)(sd);
    const double z = (*this)(sd);
    return {x, y, z};
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

void check_options(const PouringGeneratorOptions& o) {
  const PouringModel& m = o.model;
  if (o.samples_per_demonstration < 2)
    throw Error("pouring generator: samples_per_demonstration must be >= 2 (got " +
                std::to_string(o.samples_per_demonstration) + ")");
  if (o.demonstrations_per_location < 1)
    throw Error("pouring generator: demonstrations_per_location must be >= 1 (got " +
                std::to_string(o.demonstrations_per_location) + ")");
  if (m.location_depths.empty() || m.location_laterals.empty())
    throw Error("pouring generator: the location grid is empty");
  if (!(m.duration > 0.0))
    throw Error("pouring generator: duration must be > 0 (got " + format(m.duration) + ")");
  if (!(m.lateral_scale > 0.0))
    throw Error("pouring generator: lateral_scale must be > 0 (got " + format(m.lateral_scale) + ")");
}

// One demonstration at `centre` (the model of the header), its draws from `normal` in a fixed
// order: per demonstration the offsets and warps, then per sample the noise.
Demonstration demonstration_at(const Vector3d& centre, const PouringGeneratorOptions& options, Normal& normal,
                               int id, int location) {
  const PouringModel& m = options.model;
  const Quaterniond rest = about(Vector3d::UnitY(), kPi / 2);  // R0: x1 down, x2 left, x3 forward
  const int n = options.samples_per_demonstration;
  // Per demonstration: where the hands are put, how the two users time their motions, how the
  // bowl is turned, and how far the bottle is tipped (fixed draw order).
  const Vector3d delta_left = normal.vector(m.placement_sd);
  const Vector3d delta_right = normal.vector(m.placement_sd);
  const double warp_left = std::clamp(normal(m.warp_sd), -0.6, 0.6);
  const double warp_right = std::clamp(normal(m.warp_sd), -0.6, 0.6);
  const double warp_tilt = std::clamp(warp_right + normal(m.tilt_warp_sd), -0.8, 0.8);
  // The location's bowl yaw (facing the left demonstrator at x_p), and this demonstration's.
  const double location_bowl_yaw = m.bowl_yaw_gain * std::atan2(centre.y(), centre.x() - m.bowl_pivot_x);
  const double bowl_yaw = location_bowl_yaw + normal(m.bowl_yaw_sd);
  const double bowl_tilt_x2 = normal(m.bowl_tilt_sd);
  const double bowl_tilt_x3 = normal(m.bowl_tilt_sd);
  const double right_yaw_offset = normal(m.right_yaw_sd);
  const double tilt_offset = normal(m.tilt_amplitude_sd);
  const double side = centre.y() / m.lateral_scale;
  const double bowl_height = m.bowl_side_height * side * side;  // the bowl held higher at the sides

  // The pour (s = 1): the horizontal gap between the hands and the right hand's side.
  const Vector3d left_at_pour = centre + Vector3d(0, m.half_gap_in, 0) + delta_left;
  const Vector3d right_at_pour = centre + Vector3d(0, -m.half_gap_in, 0) + delta_right;
  const double gap = (left_at_pour - right_at_pour).head<2>().norm();
  const double tilt_max = m.tilt_0 + m.tilt_gap_gain * (gap - m.reference_gap) +
                          m.tilt_side_gain * right_at_pour.y() + m.tilt_bowl_gain * location_bowl_yaw +
                          tilt_offset;
  const Quaterniond left_base = about(Vector3d::UnitZ(), bowl_yaw) * rest *
                                about(Vector3d::UnitY(), bowl_tilt_x2) * about(Vector3d::UnitZ(), bowl_tilt_x3);

  Demonstration demo;
  demo.id = id;
  demo.location = location;
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) / (n - 1);
    const double s_left = approach_profile(warp(u, warp_left));
    const double s_right = approach_profile(warp(u, warp_right));
    const double tilt = tilt_max * tilt_profile(warp(u, warp_tilt));

    const Vector3d x_left =
        centre + Vector3d(0, m.half_gap_out - (m.half_gap_out - m.half_gap_in) * s_left, bowl_height) + delta_left;
    const Vector3d x_right =
        centre +
        Vector3d(0, -(m.half_gap_out - (m.half_gap_out - m.half_gap_in) * s_right),
                 m.right_height + bowl_height + m.right_lift * s_right) +
        delta_right;
    // x3 of the bottle across the pouring direction (the heading to the bowl, minus pi/2).
    const Vector3d to_left = x_left - x_right;
    const double heading = std::atan2(to_left.y(), to_left.x()) - kPi / 2;
    const double right_yaw =
        heading + m.right_yaw_gain * location_bowl_yaw + m.side_yaw * side * side + right_yaw_offset;
    const Quaterniond right_q = about(Vector3d::UnitZ(), right_yaw) * rest * about(Vector3d::UnitZ(), tilt);

    // Sensor noise, in the order: left position, right position, left rotation, right.
    Vector3d noisy_left = x_left + normal.vector(m.position_noise_sd);
    if (m.bowl_height_noise_sd > 0.0) noisy_left.z() += normal(m.bowl_height_noise_sd);
    const Vector3d noisy_right = x_right + normal.vector(m.position_noise_sd);
    const double yaw_noise = normal(m.rotation_noise_sd);
    const double x2_noise = normal(m.bowl_rotation_noise_sd);
    const double x3_noise = normal(m.bowl_rotation_noise_sd);
    const Quaterniond left_q = left_base * rotation_vector(Vector3d(yaw_noise, x2_noise, x3_noise));
    const Quaterniond right_noisy = right_q * rotation_vector(normal.vector(m.rotation_noise_sd));

    demo.time.push_back(m.duration * u);
    demo.poses.push_back(make_pose(noisy_left, w_first_positive(left_q), noisy_right, w_first_positive(right_noisy)));
  }
  return demo;
}

}  // namespace

std::vector<Demonstration> generate_pouring_demonstrations(const PouringGeneratorOptions& options) {
  check_options(options);
  const PouringModel& m = options.model;
  Normal normal(options.seed);
  std::vector<Demonstration> demos;
  int location = 0;
  for (double depth : m.location_depths) {
    for (double lateral : m.location_laterals) {
      const Vector3d centre(depth, lateral, m.location_height);
      for (int rep = 0; rep < options.demonstrations_per_location; ++rep)
        demos.push_back(demonstration_at(centre, options, normal, static_cast<int>(demos.size()), location));
      ++location;
    }
  }
  return demos;
}

Demonstration generate_pouring_demonstration_at(const Eigen::Vector3d& centre, std::uint64_t seed, int id,
                                                int location, const PouringGeneratorOptions& options) {
  check_options(options);
  if (!centre.allFinite()) throw Error("pouring generator: the location " + format(centre) + " is not finite");
  Normal normal(seed);
  return demonstration_at(centre, options, normal, id, location);
}

}  // namespace riemlab::bimanual
