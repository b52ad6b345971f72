// The model of Sec. IV on B = R3 x S3 x R3 x S3: MLE and P(q_R | x_R, q_L, x_L) recover a known
// answer on data drawn from a known Gaussian.
#include <catch2/catch.hpp>

#include <random>

#include "engine/bimanual/pose_model.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

using namespace riemlab;
using namespace riemlab::bimanual;

namespace {

S3::Point unit_quaternion(double w, double x, double y, double z) {
  return S3::Point(w, x, y, z).normalized();
}

// A known Gaussian on B with strong couplings between every factor and omega_R.
Gaussian<Bimanual> known_gaussian() {
  const Pose mean = make_pose(R3::Point(0.7, 0.15, 0.1), unit_quaternion(0.7, 0.1, 0.7, -0.1),
                              R3::Point(0.7, -0.15, 0.2), unit_quaternion(0.6, -0.3, 0.6, 0.4));
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, 12, 12> a;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) a(i, j) = normal(rng);
  // Scales: 5 cm on positions, 0.1 (tangent units) on orientations.
  Eigen::Matrix<double, 12, 1> scale;
  scale << 0.05, 0.05, 0.05, 0.1, 0.1, 0.1, 0.05, 0.05, 0.05, 0.1, 0.1, 0.1;
  const Bimanual::Matrix sigma =
      scale.asDiagonal() * (a * a.transpose() / 12.0 + 0.2 * Bimanual::Matrix::Identity()) *
      scale.asDiagonal();
  return Gaussian<Bimanual>(mean, sigma);
}

// The known answer for the true Gaussian: with parallel transport, the conditional mean is
// Exp_{mu_O}(Sigma_OI Sigma_II^-1 Log_{mu_I}(x_I)) (the fixed point of Table II row 3).
S3::Point closed_form_right_orientation(const Gaussian<Bimanual>& g, const Pose& pose) {
  const auto& s = g.covariance();
  const Eigen::Matrix<double, 9, 9> s_ii = s.topLeftCorner<9, 9>();
  const Eigen::Matrix<double, 3, 9> s_oi = s.bottomLeftCorner<3, 9>();
  const Bimanual::Tangent log = Bimanual::log(g.mean(), pose);
  // Sigma_II^-1 from its eigen decomposition (compiled once, in the engine; an Eigen factorisation
  // of a 9x9 matrix would be compiled here).
  const SymmetricEigen<Eigen::Dynamic> e = symmetric_eigen<Eigen::Dynamic>(Eigen::MatrixXd(s_ii));
  const Eigen::VectorXd y =
      e.vectors * e.values.cwiseInverse().asDiagonal() * e.vectors.transpose() * log.head<9>();
  const Eigen::Matrix<double, 3, 1> w = s_oi * y;
  return S3::exp(right_orientation(g.mean()), w);
}

}  // namespace

TEST_CASE("conditioning the true Gaussian on B gives the closed-form answer",
          "[bimanual][model]") {
  const Gaussian<Bimanual> g = known_gaussian();
  const RightOrientationModel model(g);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Pose x = g.sample(rng);
    const Estimate<S3> e = model.condition(x);
    CHECK(e.report.converged);
    CHECK(e.report.iterations <= 3);
    CHECK(S3::distance(e.gaussian.mean(), closed_form_right_orientation(g, x)) < 1e-9);
    // The same through the three-argument form.
    const Estimate<S3> e3 =
        model.condition(left_position(x), left_orientation(x), right_position(x));
    CHECK((e3.gaussian.mean() - e.gaussian.mean()).norm() == 0.0);
  }
}

TEST_CASE("the specialised conditioning on B equals the engine's generic Conditioner",
          "[bimanual][model]") {
  const Gaussian<Bimanual> g = known_gaussian();
  for (bool transport : {true, false}) {
    ConditionOptions options;
    options.parallel_transport = transport;
    options.gauss_newton.throw_if_not_converged = false;
    const RightOrientationModel model(g, options);
    const Conditioner<Bimanual, kLeftPosition, kLeftOrientation, kRightPosition> generic(g, options);
    std::mt19937_64 rng(3);
    for (int k = 0; k < 50; ++k) {
      // Inputs up to 3 standard deviations out (the sample of a Gaussian with 9x the covariance).
      const Pose x = Gaussian<Bimanual>(g.mean(), 9.0 * g.covariance()).sample(rng);
      const Estimate<S3> fast = model.condition(x);
      const Estimate<S3> slow = generic(x.head<10>());
      INFO("transport " << transport << ", sample " << k);
      CHECK(S3::distance(fast.gaussian.mean(), slow.gaussian.mean()) < 1e-12);
      CHECK((fast.gaussian.covariance() - slow.gaussian.covariance()).cwiseAbs().maxCoeff() <
            1e-12 * slow.gaussian.covariance().cwiseAbs().maxCoeff());
      CHECK(fast.report.iterations == slow.report.iterations);
      CHECK(fast.report.converged == slow.report.converged);
    }
  }
  CHECK_THROWS_AS(RightOrientationModel(g).condition(R3::Point(0, 0, 0), S3::Point(1, 1, 0, 0),
                                                     R3::Point(0, 0, 0)),
                  DomainError);
}

TEST_CASE("MLE and conditioning on B recover a known Gaussian's answer within sampling error",
          "[bimanual][model]") {
  const Gaussian<Bimanual> truth = known_gaussian();
  std::mt19937_64 rng(2017);
  constexpr int kSamples = 20000;
  Demonstration demo;
  for (int i = 0; i < kSamples; ++i) {
    demo.time.push_back(i);
    demo.poses.push_back(truth.sample(rng));
  }
  const std::vector<Demonstration> demos = {demo};
  const Estimate<Bimanual> fit = fit_pose_model(demos);
  CHECK(fit.report.converged);

  // Mean: the standard error of each tangent coordinate is sd / sqrt(N); allow 4 of them.
  const Bimanual::Tangent mean_error = Bimanual::log(truth.mean(), fit.gaussian.mean());
  for (int i = 0; i < 12; ++i)
    CHECK(std::abs(mean_error[i]) < 4.0 * std::sqrt(truth.covariance()(i, i) / kSamples));
  // Covariance: entry (i, j) has standard error ~ sqrt((S_ii S_jj + S_ij^2) / N).
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      const auto& s = truth.covariance();
      const double se = std::sqrt((s(i, i) * s(j, j) + s(i, j) * s(i, j)) / kSamples);
      CHECK(std::abs(fit.gaussian.covariance()(i, j) - s(i, j)) < 5.0 * se);
    }

  // The fitted model's conditional right orientation against the true one, at inputs drawn
  // from the truth: the regression coefficients have relative errors ~ 1/sqrt(N) ~ 0.007.
  const RightOrientationModel fitted(fit.gaussian);
  std::mt19937_64 inputs(5);
  double worst = 0.0, marginal_gap = 0.0;
  for (int k = 0; k < 50; ++k) {
    const Pose x = truth.sample(inputs);
    const S3::Point known = closed_form_right_orientation(truth, x);
    worst = std::max(worst, S3::distance(fitted.condition(x).gaussian.mean(), known));
    marginal_gap = std::max(marginal_gap, S3::distance(right_orientation(truth.mean()), known));
  }
  CHECK(worst < 0.01);
  // The test can tell: ignoring the inputs (the marginal mean) is off by far more.
  CHECK(marginal_gap > 10 * worst);
}

TEST_CASE("fit_pose_model rejects no data", "[bimanual][model]") {
  const std::vector<Demonstration> none;
  CHECK_THROWS_AS(fit_pose_model(none), DataError);
}
