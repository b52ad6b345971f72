// The run-time Manifold (engine/manifold/manifold.hpp): names and composition, sizes and
// offsets, every limit and bad input (a clear error before any work), and Table I's properties on
// many random products of R^n, S^2 and S^3 in the regimes that break implementations: zero and
// tiny tangent vectors, near the antipode of an S^2 base (the cut locus), at and near the south
// pole (where the tangent basis of eq. (5) switches rotation).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;
using test::dense;
using test::IsNear;

// ---- Names, composition, layout --------------------------------------------------------------

TEST_CASE("A manifold from the paper's notation, from composition, and its layout",
          "[runtime][manifold]") {
  const Manifold m = Manifold::parse("R1xR3xS3");
  CHECK(m.key() == "R1xR3xS3");
  CHECK(m.name() == "R1 x R3 x S3");
  CHECK(m.factor_count() == 3);
  CHECK(m.dim() == 7);
  CHECK(m.ambient_dim() == 8);
  CHECK(m.point_offset(0) == 0);
  CHECK(m.point_offset(1) == 1);
  CHECK(m.point_offset(2) == 4);
  CHECK(m.point_offset(3) == 8);
  CHECK(m.tangent_offset(2) == 4);
  CHECK(m.tangent_offset(3) == 7);
  CHECK(m == Manifold::euclidean(1) * Manifold::euclidean(3) * Manifold::sphere3());
  CHECK(m == Manifold::parse("r1 * r3 * s3"));
  CHECK(m == Manifold::parse("R^1 × R^3 × S^3"));
  CHECK(m == Manifold::parse(" R1 x R3 x S3 "));
  CHECK(m.origin() == (Eigen::VectorXd(8) << 0, 0, 0, 0, 1, 0, 0, 0).finished());
  CHECK(m.sub(std::vector<int>{2, 0}).key() == "S3xR1");
  CHECK(m.sub(std::vector<int>{1}) == Manifold::euclidean(3));
  CHECK(Manifold::parse("R64").dim() == 64);
  CHECK(Manifold::parse("R1xS2xS3xR2xS2xR3xS3xR7").factor_count() == 8);
}

TEST_CASE("The typed manifolds are views of the run-time ones", "[runtime][manifold]") {
  CHECK(runtime_manifold<S2>() == Manifold::sphere2());
  CHECK(runtime_manifold<Product<R1, S2>>().key() == "R1xS2");
  CHECK(runtime_manifold<Product<Product<R1, S2>, S3>>().key() == "R1xS2xS3");  // flattened
  CHECK(Product<R3, S3>::name() == runtime_manifold<Product<R3, S3>>().name());
}

TEST_CASE("Bad manifold names and sizes: a DimensionError naming the value, before any work",
          "[runtime][manifold][errors]") {
  CHECK_RAISES(Manifold::parse("R1xQ3"), DimensionError,
               Contains("unknown factor 'Q3'") && Contains("R<n> (1 <= n <= 1024), S2, S3"));
  CHECK_RAISES(Manifold::parse("R0"), DimensionError, Contains("R0") && Contains("1 <= n"));
  CHECK_RAISES(Manifold::parse("R01"), DimensionError, Contains("unknown factor 'R01'"));
  CHECK_RAISES(Manifold::parse("R1025"), DimensionError, Contains("R1025"));
  CHECK_RAISES(Manifold::parse("R99999999999999999999"), DimensionError, Contains("1 <= n <= 1024"));
  CHECK_RAISES(Manifold::parse(""), DimensionError, Contains("factor 1 of 1 is empty"));
  CHECK_RAISES(Manifold::parse("R1xxS2"), DimensionError, Contains("factor 2 of 3 is empty"));
  CHECK_RAISES(Manifold::parse("S2x"), DimensionError, Contains("is empty"));
  CHECK_RAISES(Manifold::parse("R1xS4"), DimensionError, Contains("'S4'"));
  // 10^6 factors: refused at the name's length, without reading it all.
  std::string huge;
  for (int i = 0; i < 1000000; ++i) huge += i ? "xR1" : "R1";
  CHECK_RAISES(Manifold::parse(huge), DimensionError, Contains("characters (at most 4096)"));
  std::string many;
  for (int i = 0; i < 65; ++i) many += i ? "xS2" : "S2";
  CHECK_RAISES(Manifold::parse(many), DimensionError, Contains("more than 64 factors"));
  CHECK_RAISES(Manifold::parse("R1000xR30"), DimensionError, Contains("dimension at most 1024"));
  CHECK_RAISES(Manifold::euclidean(0), DimensionError, Contains("got R0"));
  std::vector<FactorPtr> none;
  CHECK_RAISES(Manifold(none), DimensionError, Contains("at least one factor"));
  const Manifold m = Manifold::parse("R1xS2");
  CHECK_RAISES(m.sub(std::vector<int>{1, 1}), DimensionError, Contains("listed twice"));
  CHECK_RAISES(m.sub(std::vector<int>{2}), DimensionError, Contains("no factor 2"));
}

TEST_CASE("A point or tangent of the wrong width is a DimensionError naming both sizes",
          "[runtime][manifold][errors]") {
  const Manifold m = Manifold::parse("R1xR3xS3");
  const Eigen::VectorXd e = m.origin();
  CHECK_RAISES(m.log(e, Eigen::VectorXd::Zero(7)), DimensionError,
               Contains("Log_g: argument x") && Contains("has 8 coordinates, got 7"));
  CHECK_RAISES(m.exp(e, Eigen::VectorXd::Zero(8)), DimensionError,
               Contains("tangent vector of R1 x R3 x S3 has 7 coordinates, got 8"));
  CHECK_RAISES(Gaussian<Manifold>(m, e, Eigen::MatrixXd::Identity(6, 6)), DimensionError,
               Contains("Gaussian on R1 x R3 x S3: covariance") && Contains("7 x 7, got 6 x 6"));
  Eigen::VectorXd off = e;
  off[4] = 2.0;
  CHECK_RAISES(m.check_point(off, "here"), DomainError,
               Contains("not a unit quaternion") && Contains("(factor 2, S3, of R1 x R3 x S3)"));
  Eigen::MatrixXd out(7, 2);
  CHECK_RAISES(log_many(m, e, Eigen::MatrixXd::Zero(8, 3), out), DimensionError,
               Contains("3 inputs but 2 outputs"));
}

TEST_CASE("A split naming a factor twice, out of order, none or all: a clear error",
          "[runtime][condition][errors]") {
  const Manifold m = Manifold::parse("R1xS2xS3");
  const Gaussian<Manifold> g(m, m.origin(), Eigen::MatrixXd::Identity(6, 6));
  CHECK_RAISES(Conditioner<Manifold>(g, std::vector<int>{0, 0}), DimensionError,
               Contains("input factors [0, 0]") && Contains("factor 0 is listed twice"));
  CHECK_RAISES(Conditioner<Manifold>(g, std::vector<int>{2, 0}), DimensionError,
               Contains("increasing order"));
  CHECK_RAISES(Conditioner<Manifold>(g, std::vector<int>{}), DimensionError,
               Contains("at least one input"));
  CHECK_RAISES(Conditioner<Manifold>(g, std::vector<int>{0, 1, 2}), DimensionError,
               Contains("every factor is an input"));
  CHECK_RAISES(Conditioner<Manifold>(g, std::vector<int>{3}), DimensionError,
               Contains("there is no factor 3"));
  CHECK_RAISES(marginal(g, std::vector<int>{1, 1}), DimensionError, Contains("listed twice"));
}

// ---- Table I on random products --------------------------------------------------------------

// A random product of 1 to 8 factors drawn from R1 ... R7, S2, S3.
Manifold random_manifold(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(1, 8), kind(0, 8);
  std::vector<FactorPtr> factors;
  for (int i = count(rng); i > 0; --i) {
    const int k = kind(rng);
    factors.push_back(k < 7 ? euclidean_factor(k + 1) : k == 7 ? sphere2_factor() : sphere3_factor());
  }
  return Manifold(std::move(factors));
}

// A random point: each sphere factor uniform, each R^n factor normal.
Eigen::VectorXd random_point(const Manifold& m, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd x(m.ambient_dim());
  for (double& v : x) v = normal(rng);
  return m.project(x);
}

// A random tangent vector of length below `radius` on every sphere factor.
Eigen::VectorXd random_tangent(const Manifold& m, std::mt19937_64& rng, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(m.dim());
  for (int i = 0; i < m.factor_count(); ++i) {
    const int d = m.factor(i).dim();
    auto part = v.segment(m.tangent_offset(i), d);
    for (double& x : part) x = u(rng);
    if (!m.factor(i).euclidean()) part *= radius * u(rng) / std::max(1.0, part.norm());
  }
  return v;
}

// The largest difference of two points factor by factor, an S^3 factor up to sign (q and -q are
// the same rotation, and Exp_g(Log_g(h)) may give either).
double point_difference(const Manifold& m, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double d = 0.0;
  for (int i = 0; i < m.factor_count(); ++i) {
    const auto pa = a.segment(m.point_offset(i), m.factor(i).ambient_dim());
    const auto pb = b.segment(m.point_offset(i), m.factor(i).ambient_dim());
    double di = (pa - pb).cwiseAbs().maxCoeff();
    if (m.factor(i).name() == "S3") di = std::min(di, (pa + pb).cwiseAbs().maxCoeff());
    d = std::max(d, di);
  }
  return d;
}

TEST_CASE("Table I on 400 random products: Exp and Log inverse, transport an isometry",
          "[runtime][manifold][properties]") {
  std::mt19937_64 rng(20261221);
  for (int trial = 0; trial < 400; ++trial) {
    const Manifold m = random_manifold(rng);
    INFO(m.key() << ", trial " << trial);
    const Eigen::VectorXd g = random_point(m, rng), h = random_point(m, rng);
    // S^3's acos* logarithm inverts Exp only within pi/2 (|v| is half the angle).
    const Eigen::VectorXd v = random_tangent(m, rng, 1.5);
    const Eigen::VectorXd x = m.exp(g, v);
    m.check_point(x, "Exp_g(v)");
    CHECK_THAT(dense(m.log(g, x)), IsNear(v, 1e-9));
    CHECK(point_difference(m, m.exp(g, m.log(g, h)), h) <= 1e-9);
    CHECK(m.distance(g, h) == Approx(m.log(g, h).norm()).margin(1e-12));
    const Eigen::MatrixXd r = m.transport(g, h);
    CHECK_THAT(dense(r * r.transpose()), IsNear(Eigen::MatrixXd::Identity(m.dim(), m.dim()), 1e-12));
    // Transport along the geodesic carries its direction: R Log_g(h) = -Log_h(g).
    CHECK_THAT(dense(r * m.log(g, h)), IsNear(-m.log(h, g), 1e-8));
    // The action keeps the relative position: A_g^h(g) = h.
    CHECK_THAT(dense(m.action(g, h, g)), IsNear(h, 1e-12));
    // Zero and tiny tangent vectors.
    CHECK(m.exp(g, Eigen::VectorXd::Zero(m.dim())) == g);
    CHECK_THAT(dense(m.log(g, g)), IsNear(Eigen::VectorXd::Zero(m.dim()), 1e-15));
    // A step of 1e-8 comes back to within the rounding of the point it was added to.
    const Eigen::VectorXd tiny = 1e-8 * random_tangent(m, rng, 1.0);
    CHECK_THAT(dense(m.log(g, m.exp(g, tiny))), IsNear(tiny, 1e-15));
    // The prepared maps and the batches are the per-point maps, bit for bit.
    const MapsAt<Manifold> at(m, g);
    CHECK(at.log(x) == m.log(g, x));
    CHECK(at.exp(v) == x);
    Eigen::MatrixXd points(m.ambient_dim(), 3), logs(m.dim(), 3);
    points << x, h, g;
    log_many(m, g, points, logs);
    CHECK(logs.col(0) == m.log(g, x));
    CHECK(logs.col(1) == m.log(g, h));
  }
}

TEST_CASE("S2 factors of a product near the cut locus and the south pole",
          "[runtime][manifold][edges]") {
  const Manifold m = Manifold::parse("R1xS2xS2");
  const std::vector<Eigen::Vector3d> bases = {
      {0, 0, -1}, Eigen::Vector3d(1e-9, 0, -1).normalized(), Eigen::Vector3d(0, 1e-15, -1).normalized(),
      {0, 0, 1}, Eigen::Vector3d(0.3, -0.2, 0.9).normalized()};
  for (const Eigen::Vector3d& b : bases) {
    INFO("S2 base " << format(b));
    Eigen::VectorXd g(7);
    g << 0.5, b, Eigen::Vector3d(0, 1, 0);
    // Just inside the cut locus (pi - 1e-7 from b): Log is defined, Exp inverts it.
    Eigen::VectorXd v = Eigen::VectorXd::Zero(5);
    v[1] = std::numbers::pi - 1e-7;
    const Eigen::VectorXd x = m.exp(g, v);
    CHECK_THAT(dense(m.log(g, x)), IsNear(v, 1e-7));
    // At the antipode of the S2 base: a DomainError naming the factor.
    Eigen::VectorXd antipode = g;
    antipode.segment<3>(1) = -b;
    CHECK_RAISES(m.log(g, antipode), DomainError,
                 Contains("antipode") && Contains("(factor 1, S2, of R1 x S2 x S2)"));
    const Eigen::MatrixXd r = m.transport(g, x);
    CHECK_THAT(dense(r * r.transpose()), IsNear(Eigen::MatrixXd::Identity(5, 5), 1e-12));
  }
}

}  // namespace
}  // namespace riemlab
