// EM: the Euclidean closed forms on R^d, a never decreasing likelihood, the initialisations, and
// clear errors for degenerate data.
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
using R1S2 = Product<R1, S2>;

EmOptions exact_em(int max_steps) {
  EmOptions o;
  o.regularization = Regularization::none();
  o.max_steps = max_steps;
  o.tolerance = 1e-12;
  return o;
}

std::vector<R2::Point> random_mixture_data(std::mt19937& rng, int n) {
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> which(0, 2);
  std::vector<R2::Point> x;
  const R2::Point centres[] = {R2::Point(0, 0), R2::Point(3, 1), R2::Point(-1, 3)};
  for (int i = 0; i < n; ++i) {
    const int k = which(rng);
    x.push_back(centres[k] + R2::Point(normal(rng), 0.5 * normal(rng) + 0.3 * normal(rng)));
  }
  return x;
}

// The textbook Euclidean EM step (Bishop 9.23-9.27), written out with Eigen.
Gmm<R2> euclidean_em_step(const Gmm<R2>& g, const std::vector<R2::Point>& x) {
  const std::size_t k = g.size(), n = x.size();
  Eigen::MatrixXd r(n, k);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < k; ++c) {
      const R2::Point d = x[i] - g.component(c).mean();
      const R2::Matrix s = g.component(c).covariance();
      r(i, c) = g.prior(c) * std::exp(-0.5 * d.dot(s.inverse() * d)) /
                (2.0 * std::numbers::pi * std::sqrt(s.determinant()));
    }
    r.row(i) /= r.row(i).sum();
  }
  std::vector<double> priors;
  std::vector<Gaussian<R2>> comps;
  for (std::size_t c = 0; c < k; ++c) {
    const double nk = r.col(c).sum();
    R2::Point mu = R2::Point::Zero();
    for (std::size_t i = 0; i < n; ++i) mu += r(i, c) * x[i];
    mu /= nk;
    R2::Matrix s = R2::Matrix::Zero();
    for (std::size_t i = 0; i < n; ++i) s += r(i, c) * (x[i] - mu) * (x[i] - mu).transpose();
    comps.emplace_back(mu, s / nk);
    priors.push_back(nk / n);
  }
  return Gmm<R2>(priors, comps);
}

TEST_CASE("EM on R^2 equals the Euclidean closed-form EM step by step") {
  std::mt19937 rng(11);
  const auto x = random_mixture_data(rng, 150);
  Gmm<R2> ours = init_kmeans<R2>(x, 3, rng, Regularization::none());
  Gmm<R2> closed = ours;
  for (int s = 0; s < 5; ++s) {
    ours = fit_em<R2>(x, ours, exact_em(1)).gmm;
    closed = euclidean_em_step(closed, x);
    for (std::size_t c = 0; c < 3; ++c) {
      INFO("step " << s << ", component " << c);
      CHECK(ours.prior(c) == Approx(closed.prior(c)).margin(1e-12));
      CHECK_THAT(dense(ours.component(c).mean()), IsNear(closed.component(c).mean(), 1e-10));
      CHECK_THAT(dense(ours.component(c).covariance()), IsNear(closed.component(c).covariance(), 1e-10));
    }
  }
}

TEST_CASE("EM with K = 1 on R^3 gives the sample mean and covariance (the MLE) in one step") {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  std::vector<R3::Point> x;
  for (int i = 0; i < 40; ++i) x.push_back(R3::Point(normal(rng), 2 * normal(rng), normal(rng) + 1));
  const Gmm<R3> start({1.0}, {Gaussian<R3>(R3::Point(5, 5, 5), R3::Matrix::Identity())});
  const EmFit<R3> fit = fit_em<R3>(x, start, exact_em(10));
  R3::Point mean = R3::Point::Zero();
  for (const auto& p : x) mean += p / 40.0;
  R3::Matrix cov = R3::Matrix::Zero();
  for (const auto& p : x) cov += (p - mean) * (p - mean).transpose() / 40.0;
  CHECK_THAT(dense(fit.gmm.component(0).mean()), IsNear(mean, 1e-12));
  CHECK_THAT(dense(fit.gmm.component(0).covariance()), IsNear(cov, 1e-12));
  CHECK(fit.report.converged());
}

TEST_CASE("EM: the average log-likelihood never decreases, on 100 random R^2 data sets") {
  std::mt19937 rng(2024);
  int decreased = 0, converged = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const auto x = random_mixture_data(rng, 60 + trial);
    EmOptions o = exact_em(200);
    o.tolerance = 1e-9;
    const EmFit<R2> fit = fit_em<R2>(x, init_kmeans<R2>(x, 3, rng, Regularization::min_eigenvalue(1e-9)), o);
    const auto& l = fit.report.average_log_likelihood;
    for (std::size_t s = 1; s < l.size(); ++s) REQUIRE(l[s] >= l[s - 1]);
    decreased += fit.report.stop == EmStop::LikelihoodDecreased;
    converged += fit.report.converged();
  }
  // Exact M steps on R^d cannot decrease it: no step was rejected. (A few fits may reach the
  // step cap at this tight tolerance: EM is slow near some optima.)
  CHECK(decreased == 0);
  CHECK(converged >= 90);
}

// Four noisy demonstrations on R1 x S2 (t in [0, 2], a curve on S2).
std::vector<R1S2::Point> demonstrations(std::mt19937& rng, int per_demo) {
  std::normal_distribution<double> normal(0.0, 0.03);
  std::vector<R1S2::Point> x;
  for (int m = 0; m < 4; ++m)
    for (int n = 0; n < per_demo; ++n) {
      const double t = 2.0 * n / (per_demo - 1);
      R1S2::Point p;
      p << t, S2::exp_e(S2::Tangent(0.6 * t - 0.6 + normal(rng), 0.4 * std::sin(2 * t) + normal(rng)));
      x.push_back(p);
    }
  return x;
}

TEST_CASE("EM on R1 x S2 with shrinkage: the trace never decreases, on 30 random data sets") {
  std::mt19937 rng(99);
  int rejected = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto x = demonstrations(rng, 25 + trial);
    const EmFit<R1S2> fit = fit_em<R1S2>(x, init_time_based<0, R1S2>(x, 3));
    const auto& l = fit.report.average_log_likelihood;
    for (std::size_t s = 1; s < l.size(); ++s) REQUIRE(l[s] >= l[s - 1]);
    if (fit.report.stop == EmStop::LikelihoodDecreased) {
      ++rejected;
      CHECK(fit.report.rejected_decrease < 1e-4);
      WARN("trial " << trial << ": step " << fit.report.steps + 1 << " rejected, decrease "
           << fit.report.rejected_decrease << " from " << l.back() << " (previous gain "
           << (l.size() > 1 ? l.back() - l[l.size() - 2] : 0.0) << ")");
    }
    CHECK(std::isfinite(l.back()));
  }
  // A regularised M step on a curved manifold is not an exact maximiser, and such a step can
  // decrease the likelihood (shown below); the loop then returns the best model. Here that
  // happened only rarely and for tiny decreases, near convergence.
  CHECK(rejected <= 3);
}

TEST_CASE("EM with shrinkage on curve-like R1 x S2 data: a decreasing step is rejected, the trace stays monotone") {
  // The toy example's start-frame data with shrinkage 1e-3: the M step is not the maximiser, and
  // step 12 would lower the average log-likelihood by 5.6e-5 (measured). EM stops at step 11.
  toy::ToyExampleOptions o;
  o.seed = 2;
  o.em.max_steps = 0;  // the data only
  const auto data = toy::make_toy_example(o).local_data[0];
  const EmFit<R1S2> fit = fit_em<R1S2>(data, init_time_based<0, R1S2>(data, 3));
  INFO(fit.report.to_string());
  CHECK(fit.report.stop == EmStop::LikelihoodDecreased);
  CHECK(fit.report.rejected_decrease > 1e-5);
  const auto& l = fit.report.average_log_likelihood;
  for (std::size_t s = 1; s < l.size(); ++s) CHECK(l[s] > l[s - 1]);
  CHECK(fit.gmm.average_log_likelihood(data) == Approx(l.back()).epsilon(1e-14));
}

TEST_CASE("init_time_based: equal-width bins along t, and the closed last bin holds t_max") {
  std::vector<R1S2::Point> x;
  for (int n = 0; n <= 6; ++n) {  // t = 0, 1, ..., 6: bins [0,2) [2,4) [4,6]
    R1S2::Point p;
    p << n, S2::exp_e(S2::Tangent(0.1 * n, 0.05 * n * n));
    x.push_back(p);
  }
  TimeBasedOptions<R1S2> o;
  o.regularization = Regularization::min_eigenvalue(1e-6);
  const Gmm<R1S2> closed = init_time_based<0, R1S2>(x, 3, o);
  CHECK(closed.component(0).mean()[0] == Approx(0.5));
  CHECK(closed.component(1).mean()[0] == Approx(2.5));
  CHECK(closed.component(2).mean()[0] == Approx(5.0));  // 4, 5, 6
  o.bins = TimeBins::ReferenceHalfOpen;
  CHECK(init_time_based<0, R1S2>(x, 3, o).component(2).mean()[0] == Approx(4.5));  // 4, 5
  for (double p : closed.priors()) CHECK(p == Approx(1.0 / 3.0));
}

TEST_CASE("EM and its initialisations: degenerate data give clear errors") {
  R1S2::Point p;
  p << 0.5, S2::exp_e(S2::Tangent(0.2, 0.1));
  const std::vector<R1S2::Point> same(20, p);
  // All points equal: no time range to split, no distinct seeds, a singular covariance.
  CHECK_RAISES((init_time_based<0, R1S2>(same, 3)), DataError, Contains("same time 0.5"));
  std::mt19937 rng(5);
  CHECK_RAISES(init_kmeans<R1S2>(same, 3, rng, Regularization::shrinkage(1e-3)), DataError,
               Contains("distinct points"));
  const Gmm<R1S2> one({1.0}, {Gaussian<R1S2>(p, 0.1 * R1S2::Matrix::Identity())});
  EmOptions exact;
  exact.regularization = Regularization::none();
  CHECK_RAISES(fit_em<R1S2>(same, one, exact), CovarianceError, Contains("component 0"));
  // Fewer points than components.
  const std::vector<R1S2::Point> two(same.begin(), same.begin() + 2);
  CHECK_RAISES((init_time_based<0, R1S2>(two, 3)), DataError, Contains("2 points for 3 components"));
  const Gmm<R1S2> three({0.3, 0.3, 0.4}, std::vector<Gaussian<R1S2>>(3, one.component(0)));
  CHECK_RAISES(fit_em<R1S2>(two, three), DataError, Contains("2 data points for 3 components"));
  CHECK_RAISES(fit_em<R1S2>(std::vector<R1S2::Point>{}, one), DataError, Contains("no data"));
  // Moving points, constant space: the spatial covariance is singular without regularisation.
  std::vector<R1S2::Point> still = same;
  for (std::size_t n = 0; n < still.size(); ++n) still[n][0] = 0.1 * n;
  TimeBasedOptions<R1S2> none;
  none.regularization = Regularization::none();
  CHECK_RAISES((init_time_based<0, R1S2>(still, 2, none)), CovarianceError, Contains("component 0"));
}

TEST_CASE("EM: a component that loses all its data is a DataError naming it, never a NaN") {
  std::mt19937 rng(8);
  const auto x = random_mixture_data(rng, 100);
  const Gmm<R2> fitted = init_kmeans<R2>(x, 2, rng, Regularization::shrinkage(1e-3));
  // A third component so far away that its responsibilities underflow to 0.
  std::vector<Gaussian<R2>> comps = fitted.components();
  comps.emplace_back(R2::Point(1e3, 1e3), 0.01 * R2::Matrix::Identity());
  const Gmm<R2> start({0.4, 0.4, 0.2}, comps);
  CHECK_RAISES(fit_em<R2>(x, start), DataError, Contains("component 2 has lost its data"));
}

TEST_CASE("EM: a data point off the manifold is rejected") {
  std::vector<R1S2::Point> x(5, R1S2::Point(0.0, 0.0, 0.0, 1.0));
  x[3] << 0.0, 0.0, 0.0, 1.5;
  const Gmm<R1S2> one({1.0}, {Gaussian<R1S2>(x[0], R1S2::Matrix::Identity())});
  CHECK_RAISES(fit_em<R1S2>(x, one), DomainError, Contains("data point 3"));
}

}  // namespace
}  // namespace riemlab
