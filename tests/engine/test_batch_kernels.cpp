// The vectorised batch paths (manifold/simd_sphere2.hpp, manifold/batch.hpp, gaussian/batch.hpp,
// the S^2 MLE) against the per-point engine functions they replace, and the fast trigonometry
// (manifold/trigonometry.hpp) against the standard library.
//
// The kernels do the per-point arithmetic operation for operation without fused multiply-adds, so
// on a build without FMA (the default x86-64 target) every value must be bit for bit the
// per-point one; with FMA in the per-point code (-march=native) they may differ in the last
// place, and the check falls back to kBatchTolerance. Cases: random base points and points,
// exact and near poles, tiny and zero tangent vectors, points next to the antipode (the cut
// locus), |v| around the series switch of Exp_e (1e-6) and beyond the kernel's range (13),
// non-finite inputs; array sizes that are not multiples of the block (256) or task (4096) sizes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "engine/typed/batch.hpp"
#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;
using Point = S2::Point;
using Tangent = S2::Tangent;

constexpr double kBatchTolerance = 1e-13;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Equal bit for bit (NaN equal to NaN) without FMA; within kBatchTolerance (relative above 1)
// with it.
bool same(double batch, double single) {
  if (std::isnan(batch) || std::isnan(single)) return std::isnan(batch) && std::isnan(single);
#ifdef __FMA__
  return std::abs(batch - single) <= kBatchTolerance * std::max(1.0, std::abs(single));
#else
  return std::memcmp(&batch, &single, sizeof(double)) == 0;
#endif
}

template <class Derived>
bool same(const Eigen::MatrixBase<Derived>& batch, const Eigen::MatrixBase<Derived>& single) {
  for (Eigen::Index i = 0; i < batch.size(); ++i)
    if (!same(batch(i), single(i))) return false;
  return true;
}

// Base points: random, the poles, next to the poles, on the equator.
std::vector<Point> base_points(std::mt19937_64& rng) {
  std::vector<Point> g = {Point(0, 0, 1),          Point(0, 0, -1),
                          Point(1e-9, 0, 1).normalized(), Point(0, -1e-13, -1).normalized(),
                          Point(1, 0, 0),          Point(0.6, -0.8, 0)};
  for (int i = 0; i < 6; ++i) g.push_back(test::random_unit_vector<3>(rng));
  return g;
}

// Points around g: uniform ones, and Exp_g of tangents of every interesting length (0, tiny, the
// series range, generic, next to the antipode but outside the cut-locus tolerance).
std::vector<Point> points_around(const Point& g, std::size_t n, std::mt19937_64& rng) {
  static constexpr double kLengths[] = {
      0.0, 1e-300, 1e-160, 1e-13, 1e-8, 9.9e-7, 1.1e-6, 1e-3, 0.5, 1.0, 2.0, 3.0,
      std::numbers::pi - 1e-6, std::numbers::pi - 1e-9};
  std::vector<Point> x;
  x.reserve(n);
  std::uniform_int_distribution<int> pick(0, 2 * std::size(kLengths));
  for (std::size_t i = 0; i < n; ++i) {
    const int k = pick(rng);
    if (k >= static_cast<int>(std::size(kLengths))) {
      x.push_back(test::random_unit_vector<3>(rng));
    } else {
      const Tangent direction = test::random_unit_vector<2>(rng);
      x.push_back(S2::exp(g, kLengths[k] * direction));
    }
  }
  x.push_back(g);  // exactly the base point
  return x;
}

// ---- The fast trigonometry --------------------------------------------------------------------

TEST_CASE("trig::upper_angle and trig::sin_cos agree with the standard library") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0), length(0.0, 13.0);
  std::uniform_int_distribution<int> exponent(-300, 3);
  constexpr double kRelative = 8e-16;  // ~3.6 ulp: ours within ~3 ulp of exact, glibc within 1
  double worst_angle = 0.0, worst_sin = 0.0, worst_cos = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double scale = i % 3 == 0 ? std::ldexp(1.0, exponent(rng)) : 1.0;
    const double y = std::abs(uniform(rng)) * scale, x = uniform(rng);
    const double exact = std::atan2(y, x);
    worst_angle = std::max(worst_angle, std::abs(trig::upper_angle(y, x) - exact) / exact);
    // Arguments next to multiples of pi/2, tiny ones, and generic ones, of both signs.
    double a = length(rng);
    constexpr double kHalfPi = std::numbers::pi / 2;
    if (i % 4 == 1) a = std::nextafter(std::round(a / kHalfPi) * kHalfPi, 0.0);
    if (i % 4 == 2) a = std::ldexp(1.0, exponent(rng) - 20);
    if (i % 2 == 1) a = -a;
    const trig::SinCos sc = trig::sin_cos(a);
    const double s = std::sin(a), c = std::cos(a);
    if (s != 0.0) worst_sin = std::max(worst_sin, std::abs(sc.sin - s) / std::abs(s));
    if (c != 0.0) worst_cos = std::max(worst_cos, std::abs(sc.cos - c) / std::abs(c));
  }
  INFO("largest relative differences: angle " << worst_angle << ", sin " << worst_sin << ", cos "
                                              << worst_cos);
  CHECK(worst_angle <= kRelative);
  CHECK(worst_sin <= kRelative);
  CHECK(worst_cos <= kRelative);

  SECTION("the per-point and the kernel forms agree bit for bit") {
    for (int i = 0; i < 100000; ++i) {
      const double y = std::abs(uniform(rng)) * (i % 2 ? 1.0 : std::ldexp(1.0, exponent(rng)));
      const double x = uniform(rng);
      REQUIRE(same(trig::upper_angle_kernel(y, x), trig::upper_angle(y, x)));
      const double a = i % 5 == 0 ? 0.125 * (i % 105) : length(rng);  // includes ties of 8 t
      const trig::SinCos kernel = trig::sin_cos_kernel(a), single = trig::sin_cos(a);
      REQUIRE(same(kernel.sin, single.sin));
      REQUIRE(same(kernel.cos, single.cos));
    }
    REQUIRE(same(trig::upper_angle_kernel(1.0, 2.0), trig::upper_angle(1.0, 2.0)));  // t = 1/2
    REQUIRE(same(trig::upper_angle_kernel(3.0, -16.0), trig::upper_angle(3.0, -16.0)));  // 8t = 1.5
  }
  SECTION("exact cases and the fallbacks") {
    CHECK(trig::upper_angle(0.0, 1.0) == 0.0);
    CHECK(trig::upper_angle(1.0, 0.0) == Approx(std::numbers::pi / 2).epsilon(1e-16));
    CHECK(trig::upper_angle(0.0, -1.0) == Approx(std::numbers::pi).epsilon(1e-16));
    CHECK(trig::upper_angle(-1.0, 1.0) == std::atan2(-1.0, 1.0));  // y < 0: std::atan2
    CHECK(std::isnan(trig::upper_angle(kNaN, 1.0)));
    CHECK(trig::sin_cos(0.0).sin == 0.0);
    CHECK(trig::sin_cos(0.0).cos == 1.0);
    CHECK(trig::sin_cos(1e-300).sin == 1e-300);
    CHECK(trig::sin_cos(100.0).sin == std::sin(100.0));  // beyond the kernel: std::sin
    CHECK(std::isnan(trig::sin_cos(kNaN).sin));
    CHECK(std::isnan(trig::sin_cos(std::numeric_limits<double>::infinity()).cos));
  }
}

// ---- Log, Exp, the Gaussian: batch = per point --------------------------------------------------

TEST_CASE("log_many on S2 equals S2::log at every point") {
  std::mt19937_64 rng(21);
  for (const Point& g : base_points(rng)) {
    for (const std::size_t n : {0, 1, 255, 4999}) {
      const std::vector<Point> x = points_around(g, n, rng);
      std::vector<Tangent> out(x.size());
      log_many<S2>(g, x, out);
      for (std::size_t i = 0; i < x.size(); ++i) {
        INFO("g = " << format(g) << ", x = " << format(x[i]) << ", batch " << format(out[i])
                    << ", per point " << format(S2::log(g, x[i])));
        REQUIRE(same(out[i], S2::log(g, x[i])));
      }
    }
  }
}

TEST_CASE("exp_many on S2 equals S2::exp at every tangent vector") {
  std::mt19937_64 rng(22);
  static constexpr double kLengths[] = {0.0,  1e-300, 1e-9, 9.99e-7, 1e-6, 1.01e-6, 0.3,
                                        1.57, 3.14,   6.3,  12.99,   13.0, 13.01,   1e3};
  for (const Point& g : base_points(rng)) {
    std::vector<Tangent> v;
    std::normal_distribution<double> normal(0.0, 2.0);
    for (int i = 0; i < 3000; ++i) v.emplace_back(normal(rng), normal(rng));
    for (const double length : kLengths)
      v.push_back(length * Tangent(test::random_unit_vector<2>(rng)));
    v.emplace_back(1e200, -1e200);  // finite, but |v|^2 overflows
    std::vector<Point> out(v.size());
    exp_many<S2>(g, v, out);
    for (std::size_t i = 0; i < v.size(); ++i) {
      INFO("g = " << format(g) << ", v = " << format(v[i]) << ", batch " << format(out[i])
                  << ", per point " << format(S2::exp(g, v[i])));
      REQUIRE(same(out[i], S2::exp(g, v[i])));
    }
  }
}

TEST_CASE("log_density_many and mahalanobis_squared_many on S2 equal the per-point Gaussian") {
  std::mt19937_64 rng(23);
  for (const Point& mu : base_points(rng)) {
    Eigen::Matrix2d sigma;
    sigma << 0.09, 0.024, 0.024, 0.04;
    const Gaussian<S2> gaussian(mu, sigma);
    const std::vector<Point> x = points_around(gaussian.mean(), 3001, rng);
    std::vector<double> density(x.size()), distance(x.size());
    log_density_many<S2>(gaussian, x, density);
    mahalanobis_squared_many<S2>(gaussian, x, distance);
    for (std::size_t i = 0; i < x.size(); ++i) {
      INFO("mu = " << format(mu) << ", x = " << format(x[i]));
      REQUIRE(same(density[i], gaussian.log_density(x[i])));
      REQUIRE(same(distance[i], gaussian.mahalanobis_squared(x[i])));
    }
  }
}

TEST_CASE("the S2 batches give identical results on 1, 2, 3 threads and automatic") {
  std::mt19937_64 rng(24);
  const Point g = test::random_unit_vector<3>(rng);
  const std::vector<Point> x = points_around(g, 100'003, rng);
  std::vector<Tangent> v(x.size());
  std::normal_distribution<double> normal;
  for (Tangent& t : v) t = Tangent(normal(rng), normal(rng));
  const Gaussian<S2> gaussian(g, Eigen::Matrix2d::Identity() * 0.1);

  std::vector<Tangent> log1(x.size());
  std::vector<Point> exp1(x.size());
  std::vector<double> density1(x.size());
  log_many<S2>(g, x, log1, {1});
  exp_many<S2>(g, v, exp1, {1});
  log_density_many<S2>(gaussian, x, density1, {1});
  for (const int threads : {2, 3, 0}) {
    INFO("threads = " << threads);
    std::vector<Tangent> log_k(x.size());
    std::vector<Point> exp_k(x.size());
    std::vector<double> density_k(x.size());
    log_many<S2>(g, x, log_k, {threads});
    exp_many<S2>(g, v, exp_k, {threads});
    log_density_many<S2>(gaussian, x, density_k, {threads});
    CHECK(std::memcmp(log_k.data(), log1.data(), sizeof(Tangent) * x.size()) == 0);
    CHECK(std::memcmp(exp_k.data(), exp1.data(), sizeof(Point) * x.size()) == 0);
    CHECK(std::memcmp(density_k.data(), density1.data(), sizeof(double) * x.size()) == 0);
  }
}

// ---- Errors: the first bad point, by index and value ----------------------------------------

TEST_CASE("a bad point in an S2 batch raises the per-point error with its index") {
  std::mt19937_64 rng(25);
  const Point g = Point(0.3, -0.5, 0.8).normalized();
  std::vector<Point> x = points_around(g, 20000, rng);
  std::vector<Tangent> out(x.size());
  const Gaussian<S2> gaussian(g, Eigen::Matrix2d::Identity() * 0.1);
  std::vector<double> density(x.size());

  for (const int threads : {1, 2}) {
    INFO("threads = " << threads);
    SECTION("a non-unit point") {
      x[7] = Point(2.0, 0.0, 0.0);
      CHECK_RAISES(log_many<S2>(g, x, out, {threads}), DomainError,
                   Contains("log_many: point 7:") && Contains("(2, 0, 0) is not a point of S2"));
      CHECK_RAISES(log_density_many<S2>(gaussian, x, density, {threads}), DomainError,
                   Contains("log_density_many: point 7:") && Contains("(2, 0, 0)"));
    }
    SECTION("a point just outside the tolerance, and NaN; the lowest index wins") {
      x[15000] = Point(0.0, 0.0, 1.0 + 1.5e-6);  // in the second thread's half
      x[17000] = Point(kNaN, 0.0, 1.0);
      CHECK_RAISES(log_many<S2>(g, x, out, {threads}), DomainError,
                   Contains("log_many: point 15000:") && Contains("not a point of S2"));
      x[15000] = g;
      CHECK_RAISES(mahalanobis_squared_many<S2>(gaussian, x, density, {threads}), DomainError,
                   Contains("mahalanobis_squared_many: point 17000:") && Contains("nan"));
    }
    SECTION("a point within the tolerance is accepted as the per-point map accepts it") {
      x[9] = Point(0.0, 0.0, 1.0 + 0.9e-6);
      log_many<S2>(g, x, out, {threads});
      CHECK(same(out[9], S2::log(g, x[9])));
    }
    SECTION("the antipode (cut locus)") {
      x[4097] = -g;
      CHECK_RAISES(log_many<S2>(g, x, out, {threads}), DomainError,
                   Contains("log_many: point 4097:") && Contains("antipode"));
    }
  }
  SECTION("a non-finite tangent vector for Exp") {
    std::vector<Tangent> v(9000, Tangent(0.1, 0.2));
    v[8500] = Tangent(0.0, std::numeric_limits<double>::infinity());
    std::vector<Point> points(v.size());
    CHECK_RAISES(exp_many<S2>(g, v, points, {2}), DomainError,
                 Contains("exp_many: point 8500:") && Contains("not finite"));
    v[3] = Tangent(kNaN, 0.0);
    CHECK_RAISES(exp_many<S2>(g, v, points), DomainError,
                 Contains("exp_many: point 3:") && Contains("(nan, 0)"));
  }
  SECTION("other manifolds name the index too") {
    const std::vector<S3::Point> q = {S3::origin(), S3::Point(1.0, 1.0, 0.0, 0.0)};
    std::vector<S3::Tangent> w(q.size());
    CHECK_RAISES(log_many<S3>(S3::origin(), q, w), DomainError, Contains("log_many: point 1:"));
  }
  SECTION("sizes that do not match") {
    std::vector<Tangent> shorter(3);
    CHECK_THROWS_AS(log_many<S2>(g, x, shorter), DimensionError);
  }
}

// ---- The MLE: the kernel inside Gauss-Newton changes nothing ------------------------------------

// The weighted MLE of eq. (7) written out with the per-point S2::log, as the engine did before the
// kernel: the same iterates, the same report, the same covariance.
Estimate<S2> plain_mle(std::vector<Point> x, const std::vector<double>& w) {
  for (Point& p : x) p = S2::project(p);  // as mle does on entry
  double total = 0.0;
  for (const double wi : w) total += wi;
  std::vector<double> h(w);
  for (double& hi : h) hi /= total;
  Point mu = x[0];
  ConvergenceReport report;
  const GaussNewtonOptions options;
  for (;;) {
    Tangent delta = Tangent::Zero();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (h[i] != 0.0) delta += h[i] * S2::log(mu, x[i]);
    mu = S2::exp(mu, delta);
    if (detail::record_step(report, delta.norm(), options, "plain")) break;
  }
  Eigen::Matrix2d sigma = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (h[i] == 0.0) continue;
    const Tangent v = S2::log(mu, x[i]);
    sigma += h[i] * v * v.transpose();
  }
  return {Gaussian<S2>(mu, sigma), report};
}

TEST_CASE("mle on S2 equals the Gauss-Newton loop over S2::log") {
  std::mt19937_64 rng(26);
  Eigen::Matrix2d sigma;
  sigma << 0.09, 0.024, 0.024, 0.04;
  for (const Point& mu : base_points(rng)) {
    const Gaussian<S2> source(mu, sigma);
    std::vector<Point> x(1000);
    for (Point& p : x) p = source.sample(rng);
    x[500] = x[0];       // the first iterate itself: a flagged lane (Log = 0)
    x[501] = -x[0];      // its antipode, with weight zero: skipped, as before
    std::uniform_real_distribution<double> uniform(0.05, 1.0);
    std::vector<double> w(x.size());
    for (double& wi : w) wi = uniform(rng);
    w[501] = 0.0;
    const Estimate<S2> fast = mle<S2>(x, w);
    const Estimate<S2> plain = plain_mle(x, w);
    INFO("mu = " << format(mu));
    CHECK(fast.report.iterations == plain.report.iterations);
    CHECK(same(fast.gaussian.mean(), plain.gaussian.mean()));
    CHECK(same(fast.gaussian.covariance(), plain.gaussian.covariance()));
  }
}

}  // namespace
}  // namespace riemlab
