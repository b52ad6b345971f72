// Task parameters (26)-(27) and TP-GMM: Euclidean closed forms, round trips, input checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;
using test::dense;
using test::IsNear;
using R1R2 = Product<R1, R2>;
using R1S2 = Product<R1, S2>;

R1S2::Matrix rotation_in_tangent_plane(double theta) {
  R1S2::Matrix a = R1S2::Matrix::Identity();
  a.block<2, 2>(1, 1) << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return a;
}

TEST_CASE("Task parameters on R^3: A mu + b and A Sigma A^T (the Euclidean case of 26-27)") {
  R3::Matrix a;
  a << 0, -1, 0, 1, 0, 0, 0, 0, 2;
  const R3::Point b(1, 2, 3);
  const TaskParameters<R3> frame(a, b);
  R3::Matrix s;
  s << 2, 0.3, 0.1, 0.3, 1, 0.2, 0.1, 0.2, 0.5;
  const Gaussian<R3> local(R3::Point(0.5, -1, 2), s);
  const Gaussian<R3> global = frame.to_global(local);
  CHECK_THAT(dense(global.mean()), IsNear(R3::Point(a * local.mean() + b), 1e-15));
  CHECK_THAT(dense(global.covariance()), IsNear(R3::Matrix(a * s * a.transpose()), 1e-15));
  CHECK_THAT(dense(frame.to_local(frame.to_global(R3::Point(1, 2, -1)))), IsNear(R3::Point(1, 2, -1), 1e-15));
}

TEST_CASE("Task parameters on R1 x S2: to_local inverts to_global, and the identity at e changes nothing") {
  R1S2::Point b;
  b << 0.0, S2::exp_e(S2::Tangent(0.7, -0.4));
  const TaskParameters<R1S2> frame(rotation_in_tangent_plane(0.9), b);
  std::mt19937 rng(4);
  std::normal_distribution<double> normal(0.0, 0.6);
  for (int i = 0; i < 20; ++i) {
    R1S2::Point x;
    x << normal(rng), S2::exp_e(S2::Tangent(normal(rng), normal(rng)));
    CHECK_THAT(dense(frame.to_local(frame.to_global(x))), IsNear(x, 1e-12));
    CHECK_THAT(dense(frame.to_global(frame.to_local(x))), IsNear(x, 1e-12));
  }
  // The frame's origin is where e goes; a Gaussian at e keeps its covariance rotated by A.
  CHECK_THAT(dense(frame.to_global(R1S2::origin())), IsNear(b, 1e-15));
  const Gaussian<R1S2> at_e(R1S2::origin(), R1S2::Matrix::Identity() * 0.1);
  const auto identity = TaskParameters<R1S2>::translation(R1S2::origin()).to_global(at_e);
  CHECK_THAT(dense(identity.mean()), IsNear(at_e.mean(), 1e-15));
  CHECK_THAT(dense(identity.covariance()), IsNear(at_e.covariance(), 1e-15));
}

TEST_CASE("Task parameters: a singular A, a non-finite A or a non-unit b is rejected") {
  R1S2::Point b;
  b << 0.0, 0.0, 0.0, 1.0;
  R1S2::Matrix singular = R1S2::Matrix::Identity();
  singular(2, 2) = 0.0;
  CHECK_RAISES(TaskParameters<R1S2>(singular, b), DataError, Contains("not invertible"));
  R1S2::Matrix nan = R1S2::Matrix::Identity();
  nan(0, 1) = std::nan("");
  CHECK_RAISES(TaskParameters<R1S2>(nan, b), DataError, Contains("not finite"));
  b << 0.0, 0.0, 0.0, 1.1;
  CHECK_THROWS_AS(TaskParameters<R1S2>(R1S2::Matrix::Identity(), b), DomainError);
}

TEST_CASE("TP-GMM on R x R^2: the reproduction is the Euclidean product of the frames' GMRs") {
  std::vector<Gaussian<R1R2>> comps;
  R1R2::Matrix s;
  s << 0.3, 0.05, 0.02, 0.05, 0.2, 0.01, 0.02, 0.01, 0.1;
  for (int k = 0; k < 2; ++k) comps.emplace_back(R1R2::Point(k, 0.5 * k, -0.2 * k), s * (1 + k));
  const Gmm<R1R2> local({0.4, 0.6}, comps);
  R1R2::Matrix a1 = R1R2::Matrix::Identity(), a2 = R1R2::Matrix::Identity();
  a2.block<2, 2>(1, 1) << 0, -1, 1, 0;
  const std::vector<TaskParameters<R1R2>> frames = {
      TaskParameters<R1R2>(a1, R1R2::Point(0, 1, 0)), TaskParameters<R1R2>(a2, R1R2::Point(0, -1, 2))};
  const TpGmm<R1R2, 0> model({local, local});
  const std::vector<R1::Point> ts = {R1::Point::Constant(0.2), R1::Point::Constant(0.9)};
  const auto out = model.reproduce(frames, ts);
  REQUIRE(out.product.size() == 2);
  for (std::size_t s = 0; s < ts.size(); ++s) {
    const auto& g1 = out.frame_gmr[0][s].gaussian;
    const auto& g2 = out.frame_gmr[1][s].gaussian;
    const Eigen::Matrix2d l1 = g1.precision(), l2 = g2.precision();
    const Eigen::Matrix2d cov = (l1 + l2).inverse();
    const Eigen::Vector2d mean = cov * (l1 * g1.mean() + l2 * g2.mean());
    CHECK_THAT(dense(out.product[s].gaussian.mean()), IsNear(mean, 1e-12));
    CHECK_THAT(dense(out.product[s].gaussian.covariance()), IsNear(cov, 1e-12));
    // Each frame's GMR is the GMR of the moved GMM.
    const auto direct = Gmr<R1R2, 0>(frames[1].to_global(local))(ts[s]);
    CHECK_THAT(dense(g2.mean()), IsNear(direct.gaussian.mean(), 1e-15));
  }
  CHECK_RAISES(model.reproduce(std::vector<TaskParameters<R1R2>>{frames[0]}, ts), DimensionError,
               Contains("1 task parameters for 2 frames"));
  CHECK_RAISES(model.reproduce(frames, std::vector<R1::Point>{}), DataError, Contains("no inputs"));
}

}  // namespace
}  // namespace riemlab
