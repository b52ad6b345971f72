// GMR: the Euclidean closed form (19)-(21) on R x R^2, robustness far from the data, the batch
// call, and input checks.
#include <catch2/catch.hpp>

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

R1R2::Matrix random_spd(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  R1R2::Matrix l;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l(i, j) = normal(rng);
  return 0.3 * l * l.transpose() + 0.05 * R1R2::Matrix::Identity();
}

Gmm<R1R2> random_gmm(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  std::vector<Gaussian<R1R2>> comps;
  for (int k = 0; k < 3; ++k)
    comps.emplace_back(R1R2::Point(k, normal(rng), normal(rng)), random_spd(rng));
  return Gmm<R1R2>({0.2, 0.5, 0.3}, comps);
}

TEST_CASE("GMR on R x R^2 equals the Euclidean closed form (19)-(21) with priors") {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 10; ++trial) {
    const Gmm<R1R2> g = random_gmm(rng);
    const Gmr<R1R2, 0> gmr(g);
    for (double t : {-0.5, 0.3, 1.0, 1.7, 2.6}) {
      INFO("trial " << trial << ", t = " << t);
      Eigen::Vector3d h;
      std::vector<Eigen::Vector2d> mu(3);
      std::vector<Eigen::Matrix2d> sigma(3);
      for (int k = 0; k < 3; ++k) {
        const auto& m = g.component(k).mean();
        const auto& s = g.component(k).covariance();
        const double stt = s(0, 0);
        h[k] = g.prior(k) * std::exp(-0.5 * (t - m[0]) * (t - m[0]) / stt) / std::sqrt(stt);
        mu[k] = m.tail<2>() + s.block<2, 1>(1, 0) / stt * (t - m[0]);
        sigma[k] = s.block<2, 2>(1, 1) - s.block<2, 1>(1, 0) * s.block<1, 2>(0, 1) / stt;
      }
      h /= h.sum();
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (int k = 0; k < 3; ++k) mean += h[k] * mu[k], cov += h[k] * sigma[k];
      const auto r = gmr(R1::Point::Constant(t));
      for (int k = 0; k < 3; ++k) CHECK(r.responsibilities[k] == Approx(h[k]).margin(1e-12));
      CHECK_THAT(dense(r.gaussian.mean()), IsNear(mean, 1e-10));
      CHECK_THAT(dense(r.gaussian.covariance()), IsNear(cov, 1e-10));
      CHECK(r.mean_report.converged);
      CHECK(r.mean_report.iterations <= 2);  // linear: the weighted mean in one step, then |0|
    }
  }
}

Gmm<R1S2> curve_gmm() {
  std::vector<Gaussian<R1S2>> comps;
  R1S2::Matrix s;
  s << 0.1, 0.01, -0.005, 0.01, 0.02, 0.003, -0.005, 0.003, 0.03;
  for (int k = 0; k < 3; ++k) {
    R1S2::Point m;
    m << k, S2::exp_e(S2::Tangent(0.5 * k - 0.5, 0.2 * k));
    comps.emplace_back(m, s);
  }
  return Gmm<R1S2>({0.3, 0.3, 0.4}, comps);
}

TEST_CASE("GMR on R1 x S2: far outside the data the answer is finite (log-sum-exp), one component takes over") {
  const Gmr<R1S2, 0> gmr(curve_gmm());
  // At least 44 standard deviations of t from every component: each density underflows to 0 in
  // linear space. (Much farther, the conditional means would be shifted by more than pi and
  // conditioning on S2 itself would not converge.)
  for (double t : {-14.0, 16.0}) {
    const auto r = gmr(R1::Point::Constant(t));
    CHECK(r.gaussian.mean().allFinite());
    CHECK(r.gaussian.covariance().allFinite());
    double sum = 0.0;
    for (double h : r.responsibilities) {
      CHECK(std::isfinite(h));
      sum += h;
    }
    CHECK(sum == Approx(1.0));
    CHECK(*std::max_element(r.responsibilities.begin(), r.responsibilities.end()) == Approx(1.0));
  }
}

TEST_CASE("GMR: the batch call equals one call per input, and marginal_below = 0 conditions every component") {
  const Gmm<R1S2> g = curve_gmm();
  const Gmr<R1S2, 0> gmr(g);
  std::vector<R1::Point> ts;
  for (int s = 0; s < 25; ++s) ts.push_back(R1::Point::Constant(-0.5 + 0.125 * s));
  const auto batch = gmr(ts);
  REQUIRE(batch.size() == ts.size());
  for (std::size_t s = 0; s < ts.size(); ++s) {
    const auto one = gmr(ts[s]);
    CHECK_THAT(dense(batch[s].gaussian.mean()), IsNear(one.gaussian.mean(), 0.0));
    CHECK_THAT(dense(batch[s].gaussian.covariance()), IsNear(one.gaussian.covariance(), 0.0));
  }
  // With a single component, GMR is that component's conditioning (16-18).
  const Gmm<R1S2> single({1.0}, {g.component(1)});
  const auto r = Gmr<R1S2, 0>(single)(ts[7]);
  const auto c = condition<0>(g.component(1), ts[7]);
  CHECK_THAT(dense(r.gaussian.mean()), IsNear(c.gaussian.mean(), 1e-14));
  CHECK_THAT(dense(r.gaussian.covariance()), IsNear(c.gaussian.covariance(), 1e-14));
}

TEST_CASE("GMR with an S2 input: a non-unit input is a DomainError, bad options are rejected") {
  using S2R1 = Product<S2, R1>;
  S2R1::Point m;
  m << S2::origin(), 0.0;
  const Gmm<S2R1> g({1.0}, {Gaussian<S2R1>(m, 0.1 * S2R1::Matrix::Identity())});
  const Gmr<S2R1, 0> gmr(g);
  CHECK_THROWS_AS(gmr(S2::Point(0, 0, 3)), DomainError);
  CHECK(gmr(S2::exp_e(S2::Tangent(0.1, 0.2))).gaussian.mean().allFinite());
  GmrOptions bad;
  bad.marginal_below = 2.0;
  CHECK_RAISES((Gmr<S2R1, 0>(g, bad)), Error, Contains("marginal_below"));
}

}  // namespace
}  // namespace riemlab
