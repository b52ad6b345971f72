// The engine's algorithms on products a user builds at run time, none of which the typed tests
// use: R1xR3xS3 (time -> pose), R1xR3, R7, R1xR7 (a 7-joint arm), S2xS2xS2, R1xS2xS3, R2xS3xS3,
// R64 and an 8-factor product. Checked against closed forms that hold on every manifold:
//   - MLE on R^n: the weighted sample mean and covariance;
//   - MLE anywhere: the stationarity of Table II row 1, sum_i h_i Log_mu(x_i) = 0;
//   - conditioning at the input mean, for any split: N(mu_O, Sigma_OO - Sigma_OI Sigma_II^-1
//     Sigma_IO) (there Lambda|| = Lambda);
//   - conditioning on a Euclidean input with transport: Exp_muO(Sigma_OI Sigma_II^-1 (x_I - mu_I))
//     (docs/conventions.md), the covariance the Schur complement transported to it;
//   - GMR on R^n: eqs. (19)-(25) written out with Eigen; GMR with one component: the conditional.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using test::dense;
using test::IsNear;
using M = riemlab::Manifold;

const std::vector<std::string> kUserManifolds = {
    "R1xR3xS3", "R1xR3", "R7", "R1xR7", "S2xS2xS2", "R1xS2xS3", "R2xS3xS3", "R64",
    "R1xS2xR2xS3xR3xS2xS3xR1"};

Eigen::MatrixXd random_spd(int d, std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(d, d);
  for (double& x : a.reshaped()) x = normal(rng);
  return scale * (a * a.transpose() / d + 0.5 * Eigen::MatrixXd::Identity(d, d));
}

Eigen::VectorXd random_point(const M& m, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd x(m.ambient_dim());
  for (double& v : x) v = normal(rng);
  return m.project(x);
}

// N samples of a random Gaussian on m, as columns.
Eigen::MatrixXd samples(const Gaussian<M>& g, int n, std::mt19937_64& rng) {
  Eigen::MatrixXd x(g.manifold().ambient_dim(), n);
  for (int i = 0; i < n; ++i) x.col(i) = g.sample(rng);
  return x;
}

Eigen::MatrixXd schur_complement(const Eigen::MatrixXd& s, std::span<const int> in,
                                 std::span<const int> out) {
  const Eigen::MatrixXd s_ii = s(in, in);
  return s(out, out) - s(out, in) * Cholesky<Eigen::Dynamic>(s_ii).solve(s(in, out));
}

TEST_CASE("MLE on user products: the closed form on R^n, stationarity everywhere",
          "[runtime][mle]") {
  std::mt19937_64 rng(7);
  for (const std::string& name : kUserManifolds) {
    const M m = M::parse(name);
    INFO(name);
    const Gaussian<M> truth(m, random_point(m, rng), random_spd(m.dim(), rng, 0.05));
    const Eigen::MatrixXd x = samples(truth, 3 * m.dim() + 20, rng);
    std::vector<double> w(x.cols());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = 1.0 + (i % 3);
    const Estimate<M> e = mle(m, x, w);
    CHECK(e.report.converged);
    CHECK(e.report.iterations <= 10);
    double total = 0.0;
    for (double v : w) total += v;
    Eigen::VectorXd stationarity = Eigen::VectorXd::Zero(m.dim());
    for (Eigen::Index i = 0; i < x.cols(); ++i)
      stationarity += w[i] / total * m.log(e.gaussian.mean(), x.col(i));
    CHECK(stationarity.norm() < 1e-9);
    bool euclidean = true;
    for (int f = 0; f < m.factor_count(); ++f) euclidean = euclidean && m.factor(f).euclidean();
    if (euclidean) {
      const Eigen::Map<const Eigen::VectorXd> h(w.data(), w.size());
      const Eigen::VectorXd mean = x * h / total;
      const Eigen::MatrixXd centred = x.colwise() - mean;
      const Eigen::MatrixXd cov = centred * (h / total).asDiagonal() * centred.transpose();
      CHECK_THAT(dense(e.gaussian.mean()), IsNear(mean, 1e-12));
      CHECK_THAT(dense(e.gaussian.covariance()), IsNear(cov, 1e-12));
    }
  }
}

TEST_CASE("Conditioning on user products: at the input mean, the Schur complement, for every split",
          "[runtime][condition]") {
  std::mt19937_64 rng(11);
  for (const std::string& name : kUserManifolds) {
    const M m = M::parse(name);
    if (m.factor_count() < 2) continue;
    const Gaussian<M> joint(m, random_point(m, rng), random_spd(m.dim(), rng, 0.1));
    // Every split of up to 4 factors (all of them: 2^k - 2), of more a few.
    const int k = m.factor_count();
    const unsigned limit = k <= 4 ? (1u << k) - 1 : 24;
    for (unsigned mask = 1; mask < limit; ++mask) {
      std::vector<int> inputs;
      for (int f = 0; f < k; ++f)
        if ((mask >> f) & 1u) inputs.push_back(f);
      if (static_cast<int>(inputs.size()) == k) continue;
      INFO(name << ", inputs " << format(Eigen::Map<const Eigen::VectorXi>(inputs.data(), inputs.size()).cast<double>()));
      const Conditioner<M> c(joint, inputs);
      const FactorSplit& split = c.split();
      const Estimate<M> e = c(joint.mean()(split.input_point()));
      CHECK(e.report.converged);
      CHECK(e.report.iterations == 1);
      CHECK_THAT(dense(e.gaussian.mean()), IsNear(joint.mean()(split.output_point()), 1e-12));
      CHECK_THAT(dense(e.gaussian.covariance()),
                 IsNear(schur_complement(joint.covariance(), split.input_tangent(),
                                         split.output_tangent()), 1e-10));
      // The marginal of the outputs is the joint's block.
      const Gaussian<M> out = marginal(joint, split.output_factors());
      CHECK(out.manifold() == c.output());
      CHECK_THAT(dense(out.covariance()),
                 IsNear(joint.covariance()(split.output_tangent(), split.output_tangent()), 0.0));
    }
  }
}

TEST_CASE("Conditioning on a Euclidean input with transport reaches the closed form",
          "[runtime][condition]") {
  std::mt19937_64 rng(13);
  for (const char* name : {"R1xR3xS3", "R1xR3", "R1xR7", "R1xS2xS3"}) {
    const M m = M::parse(name);
    INFO(name);
    const Gaussian<M> joint(m, random_point(m, rng), random_spd(m.dim(), rng, 0.1));
    const std::vector<int> in_t{0};
    std::vector<int> out_t;
    for (int j = 1; j < m.dim(); ++j) out_t.push_back(j);
    const Conditioner<M> c(joint, std::vector<int>{0});
    for (const double t : {-0.8, 0.1, 1.3}) {
      Eigen::VectorXd x_in(1);
      x_in << joint.mean()[0] + t;
      const Estimate<M> e = c(x_in);
      const Eigen::MatrixXd s = joint.covariance();
      const Eigen::VectorXd shift = s(out_t, in_t) * (t / s(0, 0));
      const Eigen::VectorXd mu_o = joint.mean()(c.split().output_point());
      const Eigen::VectorXd expected = c.output().exp(mu_o, shift);
      CHECK(e.report.iterations <= 2);
      CHECK_THAT(dense(e.gaussian.mean()), IsNear(expected, 1e-12));
      const Eigen::MatrixXd r = c.output().transport(mu_o, expected);
      CHECK_THAT(dense(e.gaussian.covariance()),
                 IsNear(r * schur_complement(s, in_t, out_t) * r.transpose(), 1e-10));
    }
  }
}

TEST_CASE("GMR on R1xR7: eqs. (19)-(25) written out, and on R1xR3xS3 with one component the conditional",
          "[runtime][gmr]") {
  std::mt19937_64 rng(17);
  {
    const M m = M::parse("R1xR7");
    std::vector<Gaussian<M>> components;
    for (int k = 0; k < 3; ++k) components.emplace_back(m, random_point(m, rng), random_spd(8, rng, 0.3));
    const std::vector<double> priors{0.2, 0.5, 0.3};
    const Gmm<M> gmm(priors, components);
    const Gmr<M> gmr(gmm, std::vector<int>{0});
    const std::vector<int> in{0}, out{1, 2, 3, 4, 5, 6, 7};
    for (const double t : {-1.0, 0.0, 0.7}) {
      Eigen::VectorXd x(1);
      x << t;
      std::vector<double> h(3);
      std::vector<Eigen::VectorXd> mu(3);
      std::vector<Eigen::MatrixXd> sigma(3);
      double total = 0.0;
      for (int k = 0; k < 3; ++k) {
        const Eigen::VectorXd m_k = components[k].mean();
        const Eigen::MatrixXd s = components[k].covariance();
        const double d = t - m_k[0];
        h[k] = priors[k] * std::exp(-0.5 * d * d / s(0, 0)) / std::sqrt(2 * std::numbers::pi * s(0, 0));
        total += h[k];
        mu[k] = m_k(out) + s(out, in) * (d / s(0, 0));
        sigma[k] = schur_complement(s, in, out);
      }
      Eigen::VectorXd mean = Eigen::VectorXd::Zero(7);
      Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(7, 7);
      for (int k = 0; k < 3; ++k) {
        mean += h[k] / total * mu[k];
        cov += h[k] / total * sigma[k];
      }
      const GmrResult<M> r = gmr(x);
      CHECK_THAT(dense(r.gaussian.mean()), IsNear(mean, 1e-12));
      CHECK_THAT(dense(r.gaussian.covariance()), IsNear(cov, 1e-12));
      CHECK(r.responsibilities[1] == Approx(h[1] / total).margin(1e-14));
    }
  }
  {
    const M m = M::parse("R1xR3xS3");
    const Gaussian<M> g(m, random_point(m, rng), random_spd(7, rng, 0.1));
    const Gmr<M> gmr(Gmm<M>({1.0}, {g}), std::vector<int>{0});
    const Conditioner<M> c(g, std::vector<int>{0});
    for (const double t : {-0.5, 0.5}) {
      Eigen::VectorXd x(1);
      x << g.mean()[0] + t;
      const GmrResult<M> r = gmr(x);
      const Estimate<M> e = c(x);
      CHECK(r.gaussian.manifold().key() == "R3xS3");
      CHECK_THAT(dense(r.gaussian.mean()), IsNear(e.gaussian.mean(), 1e-15));
      CHECK_THAT(dense(r.gaussian.covariance()), IsNear(e.gaussian.covariance(), 1e-15));
    }
  }
}

TEST_CASE("EM and GMR on time -> pose (R1xR3xS3): from the time-based initialisation, on any split",
          "[runtime][em][gmr]") {
  std::mt19937_64 rng(19);
  const M m = M::parse("R1xR3xS3");
  // Three demonstrations of a pose that moves and turns over t in [0, 1].
  Eigen::MatrixXd x(8, 150);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int n = 0; n < 150; ++n) {
    const double t = (n % 50) / 49.0;
    Eigen::VectorXd tangent(7);
    tangent << 0.0, t, 0.5 * t * t, -t, 0.6 * t, 0.2 * std::sin(3 * t), 0.1;
    for (int j = 1; j < 7; ++j) tangent[j] += noise(rng);
    x.col(n) = m.exp(m.origin(), tangent);
    x(0, n) = t;
  }
  const Gmm<M> initial = init_time_based(m, x, 0, 4);
  const EmFit<M> fit = fit_em(x, initial);
  INFO(fit.report.to_string());
  for (std::size_t s = 1; s < fit.report.average_log_likelihood.size(); ++s)
    CHECK(fit.report.average_log_likelihood[s] >= fit.report.average_log_likelihood[s - 1]);
  CHECK(fit.gmm.size() == 4);
  // GMR on the time, and on time and orientation (inputs {0, 2}: several inputs).
  for (const std::vector<int>& inputs : {std::vector<int>{0}, std::vector<int>{0, 2}}) {
    const Gmr<M> gmr(fit.gmm, inputs);
    for (int n = 0; n < 150; n += 37) {
      const GmrResult<M> r = gmr(x.col(n)(gmr.split().input_point()));
      CHECK(r.mean_report.converged);
      gmr.output().check_point(r.gaussian.mean(), "GMR mean");
      // Near the data the prediction is within a few noise levels of the sample.
      const Eigen::VectorXd sample = x.col(n)(gmr.split().output_point());
      CHECK(gmr.output().distance(r.gaussian.mean(), sample) < 0.1);
    }
  }
}

}  // namespace
}  // namespace riemlab
