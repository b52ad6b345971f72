// The synthetic pouring demonstrations have the structure Sec. IV describes.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_generator.hpp"

using namespace riemlab;
using namespace riemlab::bimanual;

namespace {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

TEST_CASE("the generator is deterministic for a seed and differs between seeds",
          "[bimanual][generator]") {
  const auto a = generate_pouring_demonstrations();
  const auto b = generate_pouring_demonstrations();
  PouringGeneratorOptions other;
  other.seed = 1;
  const auto c = generate_pouring_demonstrations(other);
  REQUIRE(a.size() == 18);
  REQUIRE(c.size() == 18);
  bool all_equal = true, any_different = false;
  for (std::size_t d = 0; d < a.size(); ++d)
    for (std::size_t k = 0; k < a[d].poses.size(); ++k) {
      all_equal = all_equal && a[d].poses[k] == b[d].poses[k];
      any_different = any_different || a[d].poses[k] != c[d].poses[k];
    }
  CHECK(all_equal);
  CHECK(any_different);
}

TEST_CASE("18 demonstrations: 3 at each of 6 locations, 100 samples over 10 s",
          "[bimanual][generator]") {
  const auto demos = generate_pouring_demonstrations();
  REQUIRE(demos.size() == 18);
  for (std::size_t d = 0; d < demos.size(); ++d) {
    CHECK(demos[d].id == static_cast<int>(d));
    CHECK(demos[d].location == static_cast<int>(d / 3));
    REQUIRE(demos[d].poses.size() == 100);
    CHECK(demos[d].time.front() == 0.0);
    CHECK(demos[d].time.back() == Approx(10.0));
    for (const Pose& p : demos[d].poses) {
      CHECK(left_orientation(p).norm() == Approx(1.0).epsilon(1e-12));
      CHECK(right_orientation(p)[0] >= 0.0);  // written with w >= 0
    }
  }
  PouringGeneratorOptions too_few;
  too_few.samples_per_demonstration = 1;
  CHECK_THROWS_AS(generate_pouring_demonstrations(too_few), Error);
}

TEST_CASE("adduction then abduction, the left hand horizontal, the right hand tilting about x3",
          "[bimanual][generator]") {
  const Eigen::Vector3d down(0, 0, -1);
  for (const Demonstration& d : generate_pouring_demonstrations()) {
    const auto gap = [&](std::size_t k) {
      return (left_position(d.poses[k]) - right_position(d.poses[k])).norm();
    };
    const std::size_t n = d.poses.size(), mid = n / 2;
    // The hands come together and part again.
    CHECK(gap(mid) < gap(0) - 0.2);
    CHECK(gap(mid) < gap(n - 1) - 0.2);
    double max_tilt = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Matrix3d left = rotation_matrix(left_orientation(d.poses[k]));
      const Eigen::Matrix3d right = rotation_matrix(right_orientation(d.poses[k]));
      // The bowl stays horizontal: the left x1 axis points down within a few hundredths of a rad.
      CHECK(angle_between(left.col(0), down) < 0.05);
      // The bottle tilts about its x3 axis, which stays horizontal.
      CHECK(std::abs(right.col(2).z()) < 0.06);
      max_tilt = std::max(max_tilt, angle_between(right.col(0), down));
    }
    // At rest the bottle is upright; during the pour it is tipped well over.
    CHECK(angle_between(rotation_matrix(right_orientation(d.poses[0])).col(0), down) < 0.06);
    CHECK(max_tilt > 0.7);
  }
}

TEST_CASE("the right orientation correlates with the right position and the left pose",
          "[bimanual][generator]") {
  const auto demos = generate_pouring_demonstrations();
  const PoseModelSummary s = summarize_pose_model(fit_pose_model(demos).gaussian);
  // Strong correlations in the omega_R rows against x_R, omega_L and x_L (Fig. 8b).
  const auto block = [&](int col) { return s.correlation.block<3, 3>(9, col).cwiseAbs().maxCoeff(); };
  CHECK(block(0) > 0.5);  // x_L
  CHECK(block(3) > 0.3);  // omega_L
  CHECK(block(6) > 0.5);  // x_R
  // The left hand's rotations about x2 and x3 barely vary (the horizontal constraint).
  CHECK(std::sqrt(s.left.orientation_covariance(1, 1)) < 0.01);
  CHECK(std::sqrt(s.left.orientation_covariance(2, 2)) < 0.01);
  CHECK(std::sqrt(s.left.orientation_covariance(0, 0)) > 0.03);
}
