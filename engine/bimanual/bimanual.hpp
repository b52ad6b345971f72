// The bimanual pose manifold of Sec. IV and the demonstrations that live on it.
//
// B = R^3 x S^3 x R^3 x S^3: a point is x = (x_L, q_L, x_R, q_R), the positions (metres) and unit
// quaternions (w first) of the left and right end-effectors, 14 numbers; a tangent vector is
// (dx_L, w_L, dx_R, w_R), 12 numbers (w in S^3 tangent units: half the rotation angle).
#pragma once

#include <string>
#include <vector>

#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab::bimanual {

using Bimanual = Product<R3, S3, R3, S3>;
using Pose = Bimanual::Point;

// Factor indices of B, in order.
inline constexpr std::size_t kLeftPosition = 0;
inline constexpr std::size_t kLeftOrientation = 1;
inline constexpr std::size_t kRightPosition = 2;
inline constexpr std::size_t kRightOrientation = 3;

// Readable names of the factors (and of the 12x12 correlation matrix's blocks): the paper's
// symbols, with omega for an orientation's tangent coordinates.
inline const std::vector<std::string>& factor_names() {
  static const std::vector<std::string> names = {"x_L", "omega_L", "x_R", "omega_R"};
  return names;
}

// Builds a pose from its parts.
inline Pose make_pose(const R3::Point& x_left, const S3::Point& q_left, const R3::Point& x_right,
                      const S3::Point& q_right) {
  Pose p;
  p << x_left, q_left, x_right, q_right;
  return p;
}

inline R3::Point left_position(const Pose& p) { return Bimanual::point<kLeftPosition>(p); }
inline S3::Point left_orientation(const Pose& p) { return Bimanual::point<kLeftOrientation>(p); }
inline R3::Point right_position(const Pose& p) { return Bimanual::point<kRightPosition>(p); }
inline S3::Point right_orientation(const Pose& p) { return Bimanual::point<kRightOrientation>(p); }

// One demonstration: a time series of bimanual poses recorded at one location of the workspace.
struct Demonstration {
  int id = 0;        // the `demo` column of the CSV
  int location = 0;  // the `location` column: which workspace area it was recorded at
  std::vector<double> time;  // seconds, strictly increasing
  std::vector<Pose> poses;   // one per time, quaternions of unit norm
};

}  // namespace riemlab::bimanual
