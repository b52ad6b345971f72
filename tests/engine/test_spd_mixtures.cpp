// GMM/EM, GMR and TP-GMM on products with SPD factors, the engine's algorithms unchanged
// (engine/mixture/):
//   - EM and GMR on R1xSPD1 are those on R1xR1 of (t, log s) (eqs. 19-25 on R^n);
//   - GMR with an SPD output (time -> a 2x2 stiffness profile): EM fits noisy demonstrations of a
//     known profile, GMR at 100 steps follows it; with one component GMR is the conditional;
//   - GMR with SPD inputs (SPD2 -> R1, SPD1 -> R1): the responsibilities pi_i N(x_I; mu_iI,
//     Sigma_iII) normalised, the output the weighted mean of the conditionals (a Euclidean output);
//   - task parameters on SPD: b moves a point p to Exp_b(Log_e(p)) = b^1/2 p b^1/2 (eq. 1), the
//     covariance transported from b; TP-GMM with one frame is GMR on the moved model, with two
//     equal frames the product of two equal Gaussians (half the covariance).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/engine/spd_cases.hpp"

namespace riemlab {
namespace {

using test::dense;
using test::IsNear;
using namespace test::spd;
using M = Manifold;

// A stiffness profile on SPD2: K(t) = Exp_K0(s(t) u1 + c(t) u2), a smooth curve.
Eigen::VectorXd stiffness(double t) {
  const M m = M::parse("SPD2");
  const Eigen::VectorXd k0 = flat(Eigen::Matrix2d{{300.0, 40.0}, {40.0, 120.0}});
  const Eigen::Vector3d u1(1.2, -0.6, 0.3), u2(-0.2, 0.5, 0.8);
  return m.exp(k0, std::sin(3.0 * t) * u1 + (t * t - 0.5) * u2);
}

// Demonstrations (t, K(t) perturbed by noise of `sigma` in tangent coordinates).
Eigen::MatrixXd demonstrations(int count, double sigma, std::mt19937_64& rng) {
  const M spd2 = M::parse("SPD2");
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(5, count);
  for (int i = 0; i < count; ++i) {
    const double t = double(i % 50) / 49.0;
    Eigen::Vector3d noise(normal(rng), normal(rng), normal(rng));
    x(0, i) = t;
    x.col(i).tail(4) = spd2.exp(stiffness(t), sigma * noise);
  }
  return x;
}

TEST_CASE("SPD GMR with an SPD output: time -> stiffness, EM then 100 steps",
          "[spd][em][gmr]") {
  std::mt19937_64 rng(25301);
  const M m = M::parse("R1xSPD2");
  const Eigen::MatrixXd data = demonstrations(250, 0.03, rng);
  const EmFit<M> fit = fit_em(data, init_time_based(m, data, 0, 6));
  CHECK(fit.report.converged());
  for (std::size_t s = 1; s < fit.report.average_log_likelihood.size(); ++s)
    CHECK(fit.report.average_log_likelihood[s] >= fit.report.average_log_likelihood[s - 1] - 1e-12);
  const Gmr<M> gmr(fit.gmm, std::vector<int>{0});
  const Eigen::RowVectorXd times = Eigen::RowVectorXd::LinSpaced(100, 0.0, 1.0);
  const std::vector<GmrResult<M>> out = gmr.batch(times);
  REQUIRE(out.size() == 100);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const Gaussian<M>& g = out[k].gaussian;
    CHECK(out[k].mean_report.converged);
    CHECK_NOTHROW(gmr.output().check_point(g.mean(), "GMR mean"));
    CHECK(symmetric_eigen<Eigen::Dynamic>(g.covariance()).values[0] > 0.0);
    worst = std::max(worst, gmr.output().distance(g.mean(), stiffness(times[k])));
  }
  INFO("largest distance of the GMR mean from the profile: " << worst);
  // The profile moves by 2.7 in distance over [0, 1]; the noise is 0.03 per coordinate.
  CHECK(worst < 0.06);
}

TEST_CASE("SPD GMR with one component is the conditional", "[spd][gmr]") {
  std::mt19937_64 rng(25302);
  for (const std::string name : {"R1xSPD2", "R1xSPD3", "SPD2xR1", "SPD2xSPD2"}) {
    const M m = M::parse(name);
    INFO(name);
    const Gaussian<M> g(m, m.exp(m.origin(), random_direction(m.dim(), rng, 0.5)),
                        0.1 * random_spd(m.dim(), rng, 5.0));
    const Gmr<M> gmr(Gmm<M>({1.0}, {g}), std::vector<int>{0});
    const Conditioner<M> c(g, std::vector<int>{0});
    for (int trial = 0; trial < 4; ++trial) {
      const Eigen::VectorXd mu_in = g.mean()(c.split().input_point());
      const Eigen::VectorXd x_in = c.input().exp(mu_in, random_direction(c.input().dim(), rng, 0.4));
      const GmrResult<M> r = gmr(x_in);
      const Estimate<M> e = c(x_in);
      CHECK(c.output().distance(r.gaussian.mean(), e.gaussian.mean()) < 1e-12);
      CHECK_THAT(dense(r.gaussian.covariance()), IsNear(e.gaussian.covariance(), 1e-12));
    }
  }
}

double log_normal(const M& m, const Gaussian<M>& g, const Eigen::VectorXd& x) {
  const Eigen::VectorXd v = m.log(g.mean(), x);
  const Eigen::MatrixXd s = g.covariance();
  const double det = determinant(2.0 * std::numbers::pi * s);
  return -0.5 * v.dot(Cholesky<Eigen::Dynamic>(s).solve(v)) - 0.5 * std::log(det);
}

TEST_CASE("SPD GMR with an SPD input: responsibilities and the weighted conditionals",
          "[spd][gmr]") {
  std::mt19937_64 rng(25303);
  const M m = M::parse("SPD2xR1"), in = M::parse("SPD2");
  std::vector<Gaussian<M>> components;
  for (int k = 0; k < 3; ++k)
    components.emplace_back(m, m.exp(m.origin(), random_direction(3 + 1, rng, 0.6)),
                            0.08 * random_spd(4, rng, 4.0));
  const std::vector<double> priors{0.3, 0.5, 0.2};
  const Gmm<M> gmm(priors, components);
  const Gmr<M> gmr(gmm, std::vector<int>{0});
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd x_in = in.exp(in.origin(), random_direction(3, rng, 0.5));
    std::vector<double> h(3);
    double total = 0.0;
    std::vector<Estimate<M>> conditionals;
    for (int k = 0; k < 3; ++k) {
      const Gaussian<M> marg = marginal(components[k], std::vector<int>{0});
      h[k] = priors[k] * std::exp(log_normal(in, marg, x_in));
      total += h[k];
      conditionals.push_back(condition(components[k], std::vector<int>{0}, x_in));
    }
    const GmrResult<M> r = gmr(x_in);
    double mean = 0.0, var = 0.0;
    for (int k = 0; k < 3; ++k) {
      CHECK(r.responsibilities[k] == Approx(h[k] / total).margin(1e-12));
      mean += h[k] / total * conditionals[k].gaussian.mean()[0];
      var += h[k] / total * conditionals[k].gaussian.covariance()(0, 0);
    }
    CHECK(r.gaussian.mean()[0] == Approx(mean).margin(1e-12));
    CHECK(r.gaussian.covariance()(0, 0) == Approx(var).margin(1e-12));
  }
}

// (t, s) on R1xSPD1 as (t, log s) on R1xR1, column by column.
Eigen::MatrixXd logs_of(Eigen::MatrixXd x, int row) {
  x.row(row) = x.row(row).array().log().matrix();
  return x;
}

TEST_CASE("SPD(1) through the logarithm is R^1: EM and GMR both ways", "[spd][spd1][em][gmr]") {
  std::mt19937_64 rng(25304);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(2, 300);
  for (int i = 0; i < 300; ++i) {
    const double t = double(i % 100) / 99.0;
    x.col(i) << t, std::exp(std::sin(4.0 * t) + 0.1 * normal(rng));
  }
  const M spd1 = M::parse("R1xSPD1"), r2 = M::parse("R1xR1");
  const Eigen::MatrixXd y = logs_of(x, 1);
  const EmFit<M> a = fit_em(x, init_time_based(spd1, x, 0, 4));
  const EmFit<M> b = fit_em(y, init_time_based(r2, y, 0, 4));
  REQUIRE(a.report.steps == b.report.steps);
  CHECK_THAT(dense(Eigen::Map<const Eigen::VectorXd>(a.report.average_log_likelihood.data(),
                                                      a.report.average_log_likelihood.size())),
             IsNear(Eigen::Map<const Eigen::VectorXd>(b.report.average_log_likelihood.data(),
                                                      b.report.average_log_likelihood.size()),
                    1e-9));
  for (int k = 0; k < 4; ++k) {
    const Gaussian<M>& ga = a.gmm.components()[k];
    const Gaussian<M>& gb = b.gmm.components()[k];
    CHECK_THAT(dense(logs_of(ga.mean(), 1)), IsNear(gb.mean(), 1e-9));
    CHECK_THAT(dense(ga.covariance()), IsNear(gb.covariance(), 1e-9));
  }
  // GMR time -> SPD1 and SPD1 -> time.
  for (const int input : {0, 1}) {
    const Gmr<M> ga(a.gmm, std::vector<int>{input}), gb(b.gmm, std::vector<int>{input});
    for (const double q : {0.1, 0.45, 0.9}) {
      Eigen::VectorXd xa(1), xb(1);
      xa << (input == 0 ? q : std::exp(std::sin(4.0 * q)));
      xb << (input == 0 ? q : std::sin(4.0 * q));
      const GmrResult<M> ra = ga(xa), rb = gb(xb);
      const double out_a = input == 0 ? std::log(ra.gaussian.mean()[0]) : ra.gaussian.mean()[0];
      CHECK(out_a == Approx(rb.gaussian.mean()[0]).margin(1e-9));
      CHECK(ra.gaussian.covariance()(0, 0) == Approx(rb.gaussian.covariance()(0, 0)).margin(1e-9));
    }
  }
}

TEST_CASE("SPD task parameters and TP-GMM", "[spd][tpgmm]") {
  std::mt19937_64 rng(25305);
  const M m = M::parse("R1xSPD2"), spd2 = M::parse("SPD2");
  // A translation b moves a point p to Exp_b(Log_e(p)) = A_e^b(p) = b^1/2 p b^1/2 (eq. 1).
  const Eigen::MatrixXd bm = random_spd(2, rng, 8.0, 2.0), pm = random_spd(2, rng, 3.0);
  Eigen::VectorXd b(5), p(5);
  b << 0.0, flat(bm);
  p << 0.4, flat(pm);
  const TaskParameters<M> shift = TaskParameters<M>::translation(m, b);
  const Eigen::VectorXd moved = shift.to_global(p);
  CHECK(moved[0] == Approx(0.4).margin(1e-15));
  CHECK_THAT(dense(matrix(moved.tail(4))), IsNear(sqrtm(bm) * pm * sqrtm(bm), 1e-12 * bm.norm()));
  CHECK(m.distance(shift.to_local(moved), p) < 1e-12);
  const Gaussian<M> local(m, p, 0.05 * random_spd(4, rng, 3.0));
  const Gaussian<M> global = shift.to_global(local);
  const Eigen::MatrixXd r = m.transport(b, global.mean());
  CHECK_THAT(dense(global.covariance()), IsNear(r * local.covariance() * r.transpose(), 1e-12));

  // A local model from the stiffness demonstrations, two frames.
  const Eigen::MatrixXd data = demonstrations(150, 0.03, rng);
  const EmFit<M> fit = fit_em(data, init_time_based(m, data, 0, 4));
  // The frame's A on the SPD2 coordinates: the congruence by a rotation R of the plane,
  // Log_e(p) -> Log_e(R p R^T) (column q: mandel(R B_q R^T)), a frame turning the stiffness.
  const double angle = 0.7;
  const Eigen::Matrix2d rotation{{std::cos(angle), -std::sin(angle)},
                                 {std::sin(angle), std::cos(angle)}};
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(4, 4);
  for (int q = 0; q < 3; ++q)
    a.block(1, 1 + q, 3, 1) =
        mandel(rotation * unmandel(Eigen::VectorXd::Unit(3, q), 2) * rotation.transpose());
  const TaskParameters<M> frame(m, a, b);
  const Eigen::RowVectorXd times = Eigen::RowVectorXd::LinSpaced(20, 0.0, 1.0);
  // One frame: the product of one Gaussian is GMR on the moved model.
  const TpGmm<M> one({fit.gmm}, std::vector<int>{0});
  const auto r1 = one.reproduce(std::vector<TaskParameters<M>>{frame}, times);
  const Gmr<M> moved_gmr(frame.to_global(fit.gmm), std::vector<int>{0});
  // Two equal frames: the same mean, half the covariance.
  const TpGmm<M> two({fit.gmm, fit.gmm}, std::vector<int>{0});
  const auto r2 = two.reproduce(std::vector<TaskParameters<M>>{frame, frame}, times);
  for (int k = 0; k < 20; ++k) {
    const GmrResult<M> expected = moved_gmr(times.col(k));
    const Gaussian<M>& g1 = r1.product[k].gaussian;
    const Gaussian<M>& g2 = r2.product[k].gaussian;
    CHECK(spd2.distance(g1.mean(), expected.gaussian.mean()) < 1e-10);
    CHECK_THAT(dense(g1.covariance()), IsNear(expected.gaussian.covariance(), 1e-10));
    CHECK(spd2.distance(g2.mean(), expected.gaussian.mean()) < 1e-10);
    CHECK_THAT(dense(g2.covariance()), IsNear(0.5 * expected.gaussian.covariance(), 1e-10));
  }
}

}  // namespace
}  // namespace riemlab
