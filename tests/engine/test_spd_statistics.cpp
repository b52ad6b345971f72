// The Gaussian operations of Table II on products with SPD factors, the engine's algorithms
// unchanged (engine/gaussian/), against what holds on SPD(n):
//   - the Karcher mean (MLE, eq. 7) of commuting matrices is their log-Euclidean mean
//     Q exp(sum_i w_i log l_i) Q^T, its covariance the weighted scatter of the log-eigenvalues;
//   - the mean is equivariant under congruence and inversion (the metric is invariant), the
//     covariance's eigenvalues unchanged;
//   - the Riemannian Gaussian (eq. 6): its density at Exp_mu(L z) is N(z; 0, I) up to |L|;
//   - the product (eqs. 12-15) solves sum_p R_p Lambda_p R_p^T Log_mu(mu_p) = 0 (R_p the
//     transport mu_p -> mu), and with equal means is Lambda = sum_p Lambda_p;
//   - conditioning (eqs. 16-18) at the input mean is the Schur complement; on a Euclidean input
//     with transport Exp_muO(Sigma_OI Sigma_II^-1 (x_I - mu_I)); on an SPD input it solves the
//     stationarity of (16)-(18);
//   - SPD(1) is R^1 through the logarithm: MLE, product and conditioning on R1xSPD1 are those on
//     R1xR1 of (t, log s), which are closed forms.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <span>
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

// "SPD<n>" by appends (GCC 12's false -Wstringop-overflow on a literal + std::to_string).
M spd(int n) {
  std::string name = "SPD";
  name += std::to_string(n);
  return M::parse(name);
}

Eigen::MatrixXd random_covariance(int d, std::mt19937_64& rng, double scale) {
  return scale * random_spd(d, rng, 5.0);
}

TEST_CASE("SPD MLE: the Karcher mean of commuting matrices is the log-Euclidean mean",
          "[spd][mle]") {
  std::mt19937_64 rng(25201);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> weight(0.2, 2.0);
  for (const int n : {1, 2, 3, 5}) {
    const M m = spd(n);
    for (int trial = 0; trial < 20; ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd q = random_orthogonal(n, rng);
      const int count = 5 + trial;
      Eigen::MatrixXd logs(n, count), points(n * n, count);
      std::vector<double> w(count);
      double total = 0.0;
      for (int i = 0; i < count; ++i) {
        for (int k = 0; k < n; ++k) logs(k, i) = 0.8 * normal(rng) + (k - 1.0);
        const Eigen::VectorXd l = logs.col(i).array().exp();
        points.col(i) = flat(q * l.asDiagonal() * q.transpose());
        total += w[i] = weight(rng);
      }
      // Commuting points span only the n directions of Q's diagonal matrices: the sample
      // covariance is singular for n > 1, so a floor of 1e-13 under its eigenvalues.
      MleOptions<M> options;
      options.regularization = Regularization::min_eigenvalue(1e-13);
      const Estimate<M> e = mle(m, points, w, options);
      CHECK(e.report.converged);
      Eigen::VectorXd mean_log = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < count; ++i) mean_log += w[i] / total * logs.col(i);
      const Eigen::VectorXd mu = mean_log.array().exp();
      const Eigen::MatrixXd expected = q * mu.asDiagonal() * q.transpose();
      CHECK_THAT(dense(matrix(e.gaussian.mean())), IsNear(expected, 1e-11 * expected.norm()));
      // Log_mu(X_i) = mandel(Q diag(log l_i - log mu) Q^T): the weighted second moment of those.
      Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(m.dim(), m.dim());
      for (int i = 0; i < count; ++i) {
        const Eigen::VectorXd d = logs.col(i) - mean_log;
        const Eigen::VectorXd v = mandel(q * d.asDiagonal() * q.transpose());
        cov += w[i] / total * v * v.transpose();
      }
      cov += 1e-13 * Eigen::MatrixXd::Identity(m.dim(), m.dim());
      CHECK_THAT(dense(e.gaussian.covariance()), IsNear(cov, 1e-10));
    }
  }
}

TEST_CASE("SPD MLE: equivariant under congruence and inversion, stationary", "[spd][mle]") {
  std::mt19937_64 rng(25202);
  std::normal_distribution<double> normal;
  for (const int n : {2, 3, 4}) {
    const M m = spd(n);
    for (int trial = 0; trial < 10; ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd centre = random_spd(n, rng, 20.0);
      Eigen::MatrixXd c(n, n);
      for (double& v : c.reshaped()) v = normal(rng);
      c += 2.5 * Eigen::MatrixXd::Identity(n, n);
      const int count = 40;
      Eigen::MatrixXd x(n * n, count), moved(n * n, count), inverted(n * n, count);
      for (int i = 0; i < count; ++i) {
        const Eigen::MatrixXd s =
            matrix(m.exp(flat(centre), random_direction(m.dim(), rng, 0.1 + 0.02 * i)));
        const Eigen::MatrixXd cs = c * s * c.transpose();
        x.col(i) = flat(s);
        moved.col(i) = flat(0.5 * (cs + cs.transpose()));
        inverted.col(i) = flat(function_of(s, [](double l) { return 1.0 / l; }));
      }
      const Estimate<M> e = mle(m, x);
      const Eigen::MatrixXd mean = matrix(e.gaussian.mean());
      Eigen::VectorXd stationarity = Eigen::VectorXd::Zero(m.dim());
      for (int i = 0; i < count; ++i) stationarity += m.log(e.gaussian.mean(), x.col(i)) / count;
      CHECK(stationarity.norm() < 1e-10);
      const Estimate<M> ec = mle(m, moved);
      CHECK_THAT(dense(matrix(ec.gaussian.mean())),
                 IsNear(c * mean * c.transpose(), 1e-9 * (c * mean * c.transpose()).norm()));
      const Estimate<M> ei = mle(m, inverted);
      const Eigen::MatrixXd inverse = function_of(mean, [](double l) { return 1.0 / l; });
      CHECK_THAT(dense(matrix(ei.gaussian.mean())), IsNear(inverse, 1e-9 * inverse.norm()));
      const Eigen::VectorXd spread = symmetric_eigen<Eigen::Dynamic>(e.gaussian.covariance()).values;
      CHECK_THAT(dense(symmetric_eigen<Eigen::Dynamic>(ec.gaussian.covariance()).values),
                 IsNear(spread, 1e-9));
      CHECK_THAT(dense(symmetric_eigen<Eigen::Dynamic>(ei.gaussian.covariance()).values),
                 IsNear(spread, 1e-9));
    }
  }
}

TEST_CASE("SPD Gaussian: the density of eq. (6) at Exp_mu(L z), samples on the manifold",
          "[spd][gaussian]") {
  std::mt19937_64 rng(25203);
  for (const std::string name : {"SPD2", "R1xSPD2", "R1xR3xSPD3", "S2xSPD2"}) {
    const M m = M::parse(name);
    INFO(name);
    Eigen::VectorXd mean = m.origin();
    for (int f = 0; f < m.factor_count(); ++f)
      if (m.factor(f).name() == "SPD2") mean.segment(m.point_offset(f), 4) << 2, 0.5, 0.5, 1;
    const Gaussian<M> g(m, mean, random_covariance(m.dim(), rng, 0.1));
    const double log_det = 2.0 * g.cholesky_lower().diagonal().array().log().sum();
    CHECK(g.log_normalizer() ==
          Approx(-0.5 * (m.dim() * std::log(2 * std::numbers::pi) + log_det)).margin(1e-12));
    CHECK(g.log_density(mean) == Approx(g.log_normalizer()).margin(1e-12));
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd z = random_direction(m.dim(), rng, 0.2 + 0.05 * trial);
      const Eigen::VectorXd x = m.exp(g.mean(), g.cholesky_lower() * z);
      CHECK(g.mahalanobis_squared(x) == Approx(z.squaredNorm()).margin(1e-10));
      const Eigen::VectorXd s = g.sample(rng);
      CHECK_NOTHROW(m.check_point(s, "sample"));
    }
  }
}

TEST_CASE("SPD product of Gaussians: the stationarity of eqs. (12)-(15)", "[spd][product]") {
  std::mt19937_64 rng(25204);
  for (const std::string name : {"SPD2", "SPD3", "R1xSPD2", "S2xSPD2"}) {
    const M m = M::parse(name);
    INFO(name);
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<Gaussian<M>> factors;
      Eigen::VectorXd centre = m.origin();
      for (int p = 0; p < 3; ++p)
        factors.emplace_back(m, m.exp(centre, random_direction(m.dim(), rng, 0.6)),
                             random_covariance(m.dim(), rng, 0.2));
      const Estimate<M> e = product(factors);
      CHECK(e.report.converged);
      const Eigen::VectorXd& mu = e.gaussian.mean();
      Eigen::VectorXd gradient = Eigen::VectorXd::Zero(m.dim());
      Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(m.dim(), m.dim());
      for (const Gaussian<M>& f : factors) {
        const Eigen::MatrixXd r = m.transport(f.mean(), mu);
        const Eigen::MatrixXd l = r * f.precision() * r.transpose();
        lambda += l;
        gradient += l * m.log(mu, f.mean());
      }
      CHECK(gradient.norm() < 1e-9);
      CHECK_THAT(dense(e.gaussian.precision()), IsNear(lambda, 1e-8 * lambda.norm()));
    }
    // Equal means: the mean, with the summed precision.
    const Eigen::VectorXd mu = m.exp(m.origin(), random_direction(m.dim(), rng, 0.5));
    const std::vector<Gaussian<M>> same{Gaussian<M>(m, mu, random_covariance(m.dim(), rng, 0.1)),
                                        Gaussian<M>(m, mu, random_covariance(m.dim(), rng, 0.3))};
    const Estimate<M> e = product(same);
    CHECK(m.distance(e.gaussian.mean(), mu) < 1e-12);
    CHECK_THAT(dense(e.gaussian.precision()),
               IsNear(same[0].precision() + same[1].precision(), 1e-9));
  }
}

Eigen::MatrixXd schur_complement(const Eigen::MatrixXd& s, const std::vector<int>& in,
                                 const std::vector<int>& out) {
  const Eigen::MatrixXd s_ii = s(in, in);
  return s(out, out) - s(out, in) * Cholesky<Eigen::Dynamic>(s_ii).solve(s(in, out));
}

TEST_CASE("SPD conditioning: Schur complement at the mean, geodesic for a Euclidean input",
          "[spd][condition]") {
  std::mt19937_64 rng(25205);
  for (const std::string name : {"R1xSPD2", "R1xR3xSPD3", "R1xSPD3"}) {
    const M m = M::parse(name);
    INFO(name);
    Eigen::VectorXd centre = m.origin();
    const Gaussian<M> joint(m, m.exp(centre, random_direction(m.dim(), rng, 0.7)),
                            random_covariance(m.dim(), rng, 0.1));
    const Conditioner<M> c(joint, std::vector<int>{0});
    const Eigen::MatrixXd s = joint.covariance();
    std::vector<int> in{0}, out;
    for (int j = 1; j < m.dim(); ++j) out.push_back(j);
    const Eigen::VectorXd mu_o = joint.mean()(c.split().output_point());
    for (const double t : {0.0, -0.9, 0.4, 1.5}) {
      Eigen::VectorXd x_in(1);
      x_in << joint.mean()[0] + t;
      const Estimate<M> e = c(x_in);
      CHECK(e.report.converged);
      const Eigen::VectorXd expected = c.output().exp(mu_o, s(out, in) * (t / s(0, 0)));
      CHECK(c.output().distance(e.gaussian.mean(), expected) < 1e-11);
      const Eigen::MatrixXd r = c.output().transport(mu_o, e.gaussian.mean());
      CHECK_THAT(dense(e.gaussian.covariance()),
                 IsNear(r * schur_complement(s, in, out) * r.transpose(), 1e-10));
    }
  }
}

TEST_CASE("SPD conditioning on an SPD input: the stationarity of eqs. (16)-(18)",
          "[spd][condition]") {
  std::mt19937_64 rng(25206);
  for (const std::string name : {"SPD2xR1", "SPD2xSPD2", "S2xSPD2", "SPD3xR2"}) {
    const M m = M::parse(name);
    INFO(name);
    for (int trial = 0; trial < 8; ++trial) {
      const Gaussian<M> joint(m, m.exp(m.origin(), random_direction(m.dim(), rng, 0.8)),
                              random_covariance(m.dim(), rng, 0.1));
      const Conditioner<M> c(joint, std::vector<int>{0});
      const FactorSplit& split = c.split();
      const Eigen::VectorXd mu_in = joint.mean()(split.input_point());
      const Eigen::VectorXd x_in = c.input().exp(mu_in, random_direction(c.input().dim(), rng, 0.3));
      const Estimate<M> e = c(x_in);
      CHECK(e.report.converged);
      // x = (x_I, x_O) as a point of the joint, the precision transported to it.
      Eigen::VectorXd x(m.ambient_dim());
      x(split.input_point()) = x_in;
      x(split.output_point()) = e.gaussian.mean();
      const Eigen::MatrixXd r = m.transport(joint.mean(), x);
      const Eigen::MatrixXd lambda = r * joint.precision() * r.transpose();
      const Eigen::VectorXd eps = m.log(x, joint.mean());
      const Eigen::VectorXd gradient = lambda(split.output_tangent(), Eigen::all) * eps;
      CHECK(gradient.norm() < 1e-9);
      const Eigen::MatrixXd l_oo = lambda(split.output_tangent(), split.output_tangent());
      CHECK_THAT(dense(e.gaussian.precision()), IsNear(l_oo, 1e-8 * l_oo.norm()));
      // At the input mean: the output mean and the Schur complement.
      const Estimate<M> at_mean = c(mu_in);
      CHECK(c.output().distance(at_mean.gaussian.mean(), joint.mean()(split.output_point())) <
            1e-12);
      const std::vector<int> in(split.input_tangent().begin(), split.input_tangent().end());
      const std::vector<int> out(split.output_tangent().begin(), split.output_tangent().end());
      CHECK_THAT(dense(at_mean.gaussian.covariance()),
                 IsNear(schur_complement(joint.covariance(), in, out), 1e-10));
    }
  }
}

// (t, s) on R1xSPD1 as (t, log s) on R1xR1.
Eigen::VectorXd logs_of(const Eigen::VectorXd& x) {
  Eigen::VectorXd y = x;
  y[1] = std::log(x[1]);
  return y;
}

TEST_CASE("SPD(1) through the logarithm is R^1: MLE, product and conditioning", "[spd][spd1]") {
  std::mt19937_64 rng(25207);
  const M spd1 = M::parse("R1xSPD1"), r2 = M::parse("R1xR1");
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(2, 60), y(2, 60);
  for (int i = 0; i < 60; ++i) {
    const double t = normal(rng);
    x.col(i) << t, std::exp(0.5 * t + 0.2 * normal(rng));
    y.col(i) = logs_of(x.col(i));
  }
  const Estimate<M> a = mle(spd1, x), b = mle(r2, y);
  CHECK_THAT(dense(logs_of(a.gaussian.mean())), IsNear(b.gaussian.mean(), 1e-12));
  CHECK_THAT(dense(a.gaussian.covariance()), IsNear(b.gaussian.covariance(), 1e-12));
  const Gaussian<M> a2(spd1, Eigen::Vector2d(0.3, 2.0), Eigen::Matrix2d{{0.5, 0.1}, {0.1, 0.3}});
  const Gaussian<M> b2(r2, logs_of(Eigen::Vector2d(0.3, 2.0)), a2.covariance());
  const std::vector<Gaussian<M>> pa{a.gaussian, a2}, pb{b.gaussian, b2};
  const Estimate<M> pa_e = product(pa), pb_e = product(pb);
  CHECK_THAT(dense(logs_of(pa_e.gaussian.mean())), IsNear(pb_e.gaussian.mean(), 1e-12));
  CHECK_THAT(dense(pa_e.gaussian.covariance()), IsNear(pb_e.gaussian.covariance(), 1e-12));
  for (const double t : {-1.0, 0.2, 2.0}) {
    const Estimate<M> ca = condition(a.gaussian, std::vector<int>{0}, Eigen::VectorXd::Constant(1, t));
    const Estimate<M> cb = condition(b.gaussian, std::vector<int>{0}, Eigen::VectorXd::Constant(1, t));
    CHECK(std::log(ca.gaussian.mean()[0]) == Approx(cb.gaussian.mean()[0]).margin(1e-12));
    CHECK(ca.gaussian.covariance()(0, 0) == Approx(cb.gaussian.covariance()(0, 0)).margin(1e-12));
    const Eigen::VectorXd s = a.gaussian.mean(), sig = a.gaussian.covariance().col(0);
    CHECK(std::log(ca.gaussian.mean()[0]) ==
          Approx(std::log(s[1]) + sig[1] / sig[0] * (t - s[0])).margin(1e-12));
  }
}

}  // namespace
}  // namespace riemlab
