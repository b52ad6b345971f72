// Tracking a reference by the batch LQR of engine/control/tracking.hpp: on R^d the closed form
// u = (Su^T Q Su + R)^-1 Su^T Q (mu - Sx x0), written out here with the standard Sx and Su, to
// 1e-10; on S^2 and S^3 a trajectory that stays on the manifold, starts at the start point,
// passes through the tight means and converges in few re-linearisations; the receding horizon
// with the whole horizon equals the batch; every bad input refused before work.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "engine/control/tracking.hpp"
#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;
using test::dense;
using test::IsNear;

// A smooth reference on m: means along a curve from the origin, covariances sigma^2 I, tight
// (1e-4) at `tight` steps.
TrackingReference curve(const Manifold& m, int steps, const Eigen::VectorXd& direction,
                        double sigma, std::vector<int> tight = {}) {
  TrackingReference r;
  for (int t = 0; t < steps; ++t) {
    const double s = static_cast<double>(t) / (steps - 1);
    Eigen::VectorXd v = s * direction;
    v += 0.2 * std::sin(3.0 * s) * Eigen::VectorXd::Ones(m.dim());
    r.means.push_back(m.exp(m.origin(), v));
    const bool is_tight = std::find(tight.begin(), tight.end(), t) != tight.end();
    r.covariances.push_back(Eigen::MatrixXd::Identity(m.dim(), m.dim()) *
                            (is_tight ? 1e-4 : sigma * sigma));
  }
  return r;
}

TEST_CASE("Tracking on R^3 equals the closed-form batch LQR to 1e-10", "[control][tracking]") {
  const Manifold m = Manifold::euclidean(3);
  const int steps = 40, d = 3;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  TrackingReference r = curve(m, steps, Eigen::Vector3d(1.0, -0.5, 0.3), 0.2, {10, 39});
  for (auto& c : r.covariances) {  // correlated covariances
    Eigen::Matrix3d a;
    for (double& x : a.reshaped()) x = 0.1 * normal(rng);
    c += a * a.transpose();
  }
  TrackingOptions o;
  o.dt = 0.05;
  o.control_cost = 1e-2;
  const Eigen::Vector3d x0(0.3, 0.1, -0.2);
  const TrackingResult result = track(m, x0, r, o);
  CHECK(result.report.converged);
  CHECK(result.report.iterations <= 2);  // one step reaches the optimum, the next confirms it

  // The closed form: x = Sx x0 + Su u over the states [p; v] of t = 0..T-1 (x0 with v = 0).
  const int n = 2 * d;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n), b = Eigen::MatrixXd::Zero(n, d);
  a.topRightCorner(d, d) = o.dt * Eigen::MatrixXd::Identity(d, d);
  b.topRows(d) = 0.5 * o.dt * o.dt * Eigen::MatrixXd::Identity(d, d);
  b.bottomRows(d) = o.dt * Eigen::MatrixXd::Identity(d, d);
  Eigen::MatrixXd sx(n * steps, n), su = Eigen::MatrixXd::Zero(n * steps, d * (steps - 1));
  Eigen::MatrixXd power = Eigen::MatrixXd::Identity(n, n);
  for (int t = 0; t < steps; ++t) {
    sx.middleRows(n * t, n) = power;
    power = a * power;
    for (int k = 0; k < t; ++k) {
      Eigen::MatrixXd ak = Eigen::MatrixXd::Identity(n, n);
      for (int j = k + 1; j < t; ++j) ak = a * ak;
      su.block(n * t, d * k, n, d) = ak * b;
    }
  }
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n * steps, n * steps);
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(n * steps);
  for (int t = 0; t < steps; ++t) {
    q.block(n * t, n * t, d, d) = Cholesky<Eigen::Dynamic>(r.covariances[t]).inverse();
    mu.segment(n * t, d) = r.means[t];
  }
  Eigen::VectorXd state0(n);
  state0 << x0, Eigen::Vector3d::Zero();
  const Eigen::MatrixXd lhs =
      su.transpose() * q * su + o.control_cost * Eigen::MatrixXd::Identity(su.cols(), su.cols());
  const Eigen::VectorXd u =
      Cholesky<Eigen::Dynamic>(lhs).solve(su.transpose() * q * (mu - sx * state0));
  CHECK_THAT(dense(Eigen::Map<const Eigen::VectorXd>(result.controls.data(), result.controls.size())),
             IsNear(u, 1e-10));
  const Eigen::VectorXd x = sx * state0 + su * u;
  for (int t = 0; t < steps; ++t) {
    CHECK_THAT(dense(result.states.col(t)), IsNear(x.segment(n * t, d), 1e-10));
    CHECK_THAT(dense(result.velocities.col(t)), IsNear(x.segment(n * t + d, d), 1e-10));
  }
  const double cost = (x - mu).dot(q * (x - mu)) + o.control_cost * u.squaredNorm();
  CHECK(result.cost == Approx(cost).epsilon(1e-9));
  // The receding horizon over the whole remaining reference is the batch, step for step.
  const TrackingResult receding = track_receding(m, x0, r, steps, o);
  CHECK_THAT(dense(receding.states), IsNear(result.states, 1e-9));
}

TEST_CASE("Tracking on S2 and S3: on the manifold, from the start, through the tight means",
          "[control][tracking]") {
  for (const char* name : {"S2", "S3", "R1xS2", "R3xS3"}) {
    const Manifold m = Manifold::parse(name);
    INFO(name);
    // Within the injectivity radius of S^3 (pi/2 in its tangent units, half angles).
    const double scale = m.factor(m.factor_count() - 1).name() == "S3" ? 0.5 : 1.0;
    Eigen::VectorXd direction = Eigen::VectorXd::Constant(m.dim(), 0.6 * scale);
    direction[0] = 1.1 * scale;
    const int steps = 60;
    const TrackingReference r = curve(m, steps, direction, 0.5, {20, 59});
    Eigen::VectorXd start_v = Eigen::VectorXd::Constant(m.dim(), -0.2);
    const Eigen::VectorXd start = m.exp(m.origin(), start_v);
    for (const bool transport : {true, false}) {
      TrackingOptions o;
      o.dt = 0.05;
      o.control_cost = 1e-3;
      o.transport_precisions = transport;
      const TrackingResult t = track(m, start, r, o);
      INFO("transport " << transport << ": " << t.report.to_string());
      CHECK(t.report.converged);
      CHECK(t.report.iterations <= 15);
      CHECK(t.states.col(0) == m.project(start));
      for (Eigen::Index s = 0; s < t.states.cols(); ++s) m.check_point(t.states.col(s), "state");
      // Precision 1e4 pulls the state to within a few sigma of the mean (sigma = 0.01).
      CHECK(m.distance(t.states.col(20), r.means[20]) < 0.05);
      CHECK(m.distance(t.states.col(59), r.means[59]) < 0.05);
      // Cheaper than standing still at the start.
      TrackingOptions one = o;
      one.gauss_newton = {1e-10, 1, false};  // one iteration: the first linearisation's answer
      CHECK(t.cost <= track(m, start, r, one).cost * (1.0 + 1e-12));
    }
  }
}

TEST_CASE("Tracking: bad input is refused before work", "[control][tracking][errors]") {
  const Manifold m = Manifold::sphere2();
  TrackingReference r = curve(m, 5, Eigen::Vector2d(0.5, 0.0), 0.3);
  const Eigen::Vector3d start(0, 0, 1);
  TrackingOptions o;
  o.dt = 0.0;
  CHECK_RAISES(track(m, start, r, o), Error, Contains("dt > 0"));
  TrackingReference one = r;
  one.means.resize(1);
  one.covariances.resize(1);
  CHECK_RAISES(track(m, start, one), DataError, Contains("1 steps (at least 2)"));
  TrackingReference mismatched = r;
  mismatched.covariances.pop_back();
  CHECK_RAISES(track(m, start, mismatched), DimensionError, Contains("4 covariances for 5 means"));
  TrackingReference bad = r;
  bad.covariances[2](0, 0) = -1.0;
  CHECK_RAISES(track(m, start, bad), CovarianceError,
               Contains("reference step 2") && Contains("not positive definite"));
  CHECK_RAISES(track(m, Eigen::Vector3d(0, 0, 2), r), DomainError, Contains("track: start"));
  const TrackingReference huge = curve(Manifold::euclidean(3), 1001, Eigen::Vector3d::Ones(), 0.3);
  CHECK_RAISES(track(Manifold::euclidean(3), Eigen::Vector3d::Zero(), huge), DataError,
               Contains("3003 unknowns") && Contains("track_receding"));
  CHECK_RAISES(track_receding(m, start, r, 1), DataError, Contains("a horizon of 1 steps"));
}

}  // namespace
}  // namespace riemlab
