// The GMM itself: validation, log-density by log-sum-exp, responsibilities; k-means.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;

Gmm<R2> two_blobs() {
  return Gmm<R2>({0.3, 0.7}, {Gaussian<R2>(R2::Point(0, 0), R2::Matrix::Identity()),
                              Gaussian<R2>(R2::Point(3, 1), 0.5 * R2::Matrix::Identity())});
}

TEST_CASE("Gmm: the density is the prior-weighted sum of the Euclidean Gaussians on R^2") {
  const Gmm<R2> g = two_blobs();
  for (const R2::Point& x : {R2::Point(0.2, -0.4), R2::Point(2.0, 1.5), R2::Point(-1.0, 4.0)}) {
    auto normal = [&](const R2::Point& mu, double var) {
      return std::exp(-0.5 * (x - mu).squaredNorm() / var) / (2.0 * std::numbers::pi * var);
    };
    const double expected = 0.3 * normal(R2::Point(0, 0), 1.0) + 0.7 * normal(R2::Point(3, 1), 0.5);
    CHECK(g.density(x) == Approx(expected).epsilon(1e-12));
    const auto h = g.responsibilities(x);
    CHECK(h[0] == Approx(0.3 * normal(R2::Point(0, 0), 1.0) / expected).epsilon(1e-12));
    CHECK(h[0] + h[1] == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("Gmm: far from every component the log-density is finite and the responsibilities are not NaN") {
  const Gmm<R2> g = two_blobs();
  const R2::Point far(1e4, -2e4);  // every density underflows to 0 in linear space
  CHECK(g.density(far) == 0.0);
  const double l = g.log_density(far);
  CHECK(std::isfinite(l));
  CHECK(l < -1e8);
  const auto h = g.responsibilities(far);
  CHECK(std::isfinite(h[0]));
  CHECK(std::isfinite(h[1]));
  CHECK(h[0] + h[1] == Approx(1.0));
}

TEST_CASE("Gmm: invalid priors and sizes are rejected with the value named") {
  const Gaussian<R2> a(R2::Point(0, 0), R2::Matrix::Identity());
  CHECK_RAISES(Gmm<R2>({0.5, 0.6}, {a, a}), DataError, Contains("sum to 1.1"));
  CHECK_RAISES(Gmm<R2>({1.5, -0.5}, {a, a}), DataError, Contains("prior 1 is -0.5"));
  CHECK_RAISES(Gmm<R2>({1.0}, {a, a}), DimensionError, Contains("1 priors for 2 components"));
  CHECK_RAISES(Gmm<R2>({}, {}), DataError, Contains("no components"));
  CHECK_RAISES(Gmm<R2>({std::nan("")}, {a}), DataError, Contains("prior 0"));
  CHECK_RAISES(two_blobs().average_log_likelihood({}), DataError, Contains("no data"));
}

TEST_CASE("Gmm on S2: a non-unit point is rejected") {
  const Gmm<S2> g({1.0}, {Gaussian<S2>(S2::origin(), 0.1 * S2::Matrix::Identity())});
  CHECK_THROWS_AS(g.log_density(S2::Point(0, 0, 2)), DomainError);
}

// Three well-separated clusters on S2, 30 points each.
std::vector<S2::Point> three_clusters_on_s2(std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.05);
  const S2::Point centres[] = {S2::exp_e(S2::Tangent(0.8, 0.0)), S2::exp_e(S2::Tangent(-0.5, 0.7)),
                               S2::exp_e(S2::Tangent(-0.4, -0.9))};
  std::vector<S2::Point> x;
  for (const S2::Point& c : centres)
    for (int n = 0; n < 30; ++n) x.push_back(S2::exp(c, S2::Tangent(noise(rng), noise(rng))));
  return x;
}

TEST_CASE("kmeans on S2 separates three clusters, and the GMM it initialises has their sizes as priors") {
  std::mt19937 rng(7);
  const auto x = three_clusters_on_s2(rng);
  const KMeansResult<S2> r = kmeans<S2>(x, 3, rng);
  CHECK(r.converged);
  for (int c = 0; c < 3; ++c) {
    const int label = r.labels[30 * c];
    for (int n = 0; n < 30; ++n) CHECK(r.labels[30 * c + n] == label);
  }
  CHECK(r.labels[0] != r.labels[30]);
  CHECK(r.labels[30] != r.labels[60]);
  CHECK(r.labels[0] != r.labels[60]);
  const Gmm<S2> g = init_kmeans<S2>(x, 3, rng, Regularization::shrinkage(1e-3));
  for (double p : g.priors()) CHECK(p == Approx(1.0 / 3.0));
}

TEST_CASE("kmeans: degenerate data give a clear DataError") {
  std::mt19937 rng(1);
  const std::vector<S2::Point> same(10, S2::exp_e(S2::Tangent(0.3, 0.1)));
  CHECK_RAISES(kmeans<S2>(same, 3, rng), DataError, Contains("fewer than 3 distinct points"));
  const std::vector<S2::Point> two(2, S2::origin());
  CHECK_RAISES(kmeans<S2>(two, 3, rng), DataError, Contains("2 data points for 3 clusters"));
  CHECK_RAISES(kmeans<S2>(two, 0, rng), DataError, Contains(">= 1"));
}

}  // namespace
}  // namespace riemlab
