// The numbers behind Figs. 6, 7 and 8: box statistics, mean poses with their covariances, the
// correlation matrix with its blocks, and a reproduction.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/box_statistics.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pouring_generator.hpp"

using namespace riemlab;
using namespace riemlab::bimanual;

TEST_CASE("box statistics: quartiles by interpolation, whiskers, outliers with their indices",
          "[bimanual][box]") {
  // 1..9 and two outliers, 20 (beyond 1.5 IQR) and 40 (beyond 3 IQR), placed at indices 3 and 0.
  const std::vector<double> values = {40, 1, 2, 20, 3, 4, 5, 6, 7, 8, 9};
  const BoxStatistics box = box_statistics(values);
  // Sorted: 1 2 3 4 5 6 7 8 9 20 40; positions 2.5, 5, 7.5 (p (n - 1), n = 11).
  CHECK(box.count == 11);
  CHECK(box.lower_quartile == 3.5);
  CHECK(box.median == 6.0);
  CHECK(box.upper_quartile == 8.5);
  CHECK(box.interquartile_range() == 5.0);
  // Fences 3.5 - 7.5 = -4 and 8.5 + 7.5 = 16; far fences -11.5 and 23.5.
  CHECK(box.lower_whisker == 1.0);
  CHECK(box.upper_whisker == 9.0);
  REQUIRE(box.outliers.size() == 2);
  CHECK(box.outliers[0].index == 3);
  CHECK(box.outliers[0].value == 20.0);
  CHECK_FALSE(box.outliers[0].far);
  CHECK(box.outliers[1].index == 0);
  CHECK(box.outliers[1].far);
  CHECK(box.minimum == 1.0);
  CHECK(box.maximum == 40.0);

  CHECK(box_statistics(std::vector<double>{2.0}).median == 2.0);
  CHECK_THROWS_AS(box_statistics(std::vector<double>{}), DataError);
  CHECK_THROWS_AS(box_statistics(std::vector<double>{1.0, std::nan("")}), DataError);
  CHECK_THROWS_AS(quantile_of_sorted(std::vector<double>{1.0}, 1.5), DataError);
}

TEST_CASE("the tip of a frame axis does not move under rotation about that axis",
          "[bimanual][figures]") {
  const S3::Point q(std::cos(0.3), 0.0, std::sin(0.3), 0.0);  // 0.6 rad about y
  const Eigen::Matrix3d about_x1 = Eigen::Vector3d(0.01, 0, 0).asDiagonal();
  CHECK(axis_tip_covariance(q, about_x1, 0).norm() < 1e-15);
  // Rotation about x1 by the tangent w = (a, 0, 0) (angle 2a) moves the x2 tip along x3 by ~2a.
  const Eigen::Matrix3d c = axis_tip_covariance(q, about_x1, 1);
  const Eigen::Vector3d x3 = rotation_matrix(q).col(2);
  CHECK(x3.dot(c * x3) == Approx(4 * 0.01));
  CHECK((c - 4 * 0.01 * x3 * x3.transpose()).norm() < 1e-12);
  CHECK_THROWS_AS(axis_tip_covariance(q, about_x1, 3), DimensionError);
}

TEST_CASE("rotation_matrix follows the w-first Hamilton convention", "[bimanual][figures]") {
  const double a = 0.4;
  const S3::Point q(std::cos(a / 2), 0, 0, std::sin(a / 2));  // a about z
  const Eigen::Matrix3d r = rotation_matrix(q);
  CHECK((r.col(0) - Eigen::Vector3d(std::cos(a), std::sin(a), 0)).norm() < 1e-15);
}

TEST_CASE("the pose model summary: means, blocks, correlations (Fig. 8)", "[bimanual][figures]") {
  const auto demos = generate_pouring_demonstrations();
  const Gaussian<Bimanual> g = fit_pose_model(demos).gaussian;
  const PoseModelSummary s = summarize_pose_model(g);
  CHECK(s.left.mean_position == left_position(g.mean()));
  CHECK(s.right.mean_orientation == right_orientation(g.mean()));
  CHECK(s.right.orientation_covariance == g.covariance().block<3, 3>(9, 9));
  CHECK(s.left.position_covariance == g.covariance().block<3, 3>(0, 0));
  CHECK((s.left.axes * s.left.axes.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);

  CHECK(s.correlation.diagonal() == Matrix12::Identity().diagonal());
  CHECK((s.correlation - s.correlation.transpose()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(s.correlation.cwiseAbs().maxCoeff() <= 1.0);
  CHECK(s.correlation(9, 0) ==
        Approx(g.covariance()(9, 0) / std::sqrt(g.covariance()(9, 9) * g.covariance()(0, 0))));

  REQUIRE(s.blocks.size() == 4);
  CHECK(s.blocks[1].name == "omega_L");
  CHECK(s.blocks[3].offset == 9);
  CHECK(s.blocks[3].size == 3);
  REQUIRE(s.reproduction_blocks.size() == 2);
  CHECK(s.reproduction_blocks[0].row == 9);
  CHECK(s.reproduction_blocks[0].rows == 3);
  CHECK(s.reproduction_blocks[0].col == 0);
  CHECK(s.reproduction_blocks[0].cols == 9);
  CHECK(s.reproduction_blocks[1].row == 0);
  CHECK(s.reproduction_blocks[1].cols == 3);

  const json::Value v = to_json(s);
  CHECK(v["correlation"].matrix().size() == 12);
  CHECK(v["right"]["axis_tip_covariances_unit_axis"].size() == 3);

  Matrix12 singular = g.covariance();
  singular(4, 4) = 0.0;
  CHECK_THROWS_AS(correlation_matrix(singular), CovarianceError);
}

TEST_CASE("a reproduction keeps the demonstrated inputs and replaces the right orientation",
          "[bimanual][figures]") {
  const auto demos = generate_pouring_demonstrations();
  const RightOrientationModel model(fit_pose_model(demos).gaussian);
  const Reproduction r = reproduce(model, demos[4]);
  CHECK(r.demonstration_id == 4);
  REQUIRE(r.reproduced.size() == demos[4].poses.size());
  double mean_error = 0.0;
  for (std::size_t k = 0; k < r.reproduced.size(); ++k) {
    CHECK(r.reproduced[k].head<10>() == demos[4].poses[k].head<10>());
    const S3::Point q_hat = right_orientation(r.reproduced[k]);
    CHECK(q_hat == model.condition(demos[4].poses[k]).gaussian.mean());
    CHECK(r.rotation_error[k] == Approx(model.rotation_error(demos[4].poses[k])));
    mean_error += r.rotation_error[k] / r.reproduced.size();
  }
  // The training data's own reproduction is closer than a constant orientation would be.
  double constant_error = 0.0;
  for (const Pose& p : demos[4].poses)
    constant_error += S3::distance(right_orientation(model.joint().mean()), right_orientation(p)) /
                      demos[4].poses.size();
  CHECK(mean_error < 0.6 * constant_error);
  CHECK(to_json(r)["reproduced"].size() == r.reproduced.size());
}
