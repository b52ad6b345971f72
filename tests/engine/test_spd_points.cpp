// SPD(n) as a factor of run-time manifolds: its names and limits, its layout in products
// (R1xSPD2, R1xR3xSPD3, S2xSPD2), the prepared and batch maps bit for bit the per-point ones, and
// bad input: a DomainError naming the value (not symmetric, with the entries; not positive
// definite, with the smallest eigenvalue; not finite; a tangent vector out of range).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/engine/spd_cases.hpp"

namespace riemlab {
namespace {

using Catch::Matchers::Contains;
using test::dense;
using test::IsNear;
using namespace test::spd;

Eigen::VectorXd point2(double a, double b, double c, double d) {
  Eigen::VectorXd x(4);
  x << a, b, c, d;
  return x;
}

TEST_CASE("SPD<n> names, sizes and limits", "[spd][manifold]") {
  const Manifold m = Manifold::parse("SPD3");
  CHECK(m.key() == "SPD3");
  CHECK(m.dim() == 6);
  CHECK(m.ambient_dim() == 9);
  CHECK(m == Manifold::parse("spd3"));
  CHECK(m == Manifold({spd_factor(3)}));
  CHECK(Manifold::parse("SPD1").dim() == 1);
  CHECK(Manifold::parse("SPD16").dim() == 136);
  CHECK(Manifold::parse("SPD16").ambient_dim() == 256);
  CHECK(factor_kinds_help() == "R<n> (1 <= n <= 1024), S2, S3, SPD<n> (1 <= n <= 16)");
  CHECK_RAISES(Manifold::parse("SPD0"), DimensionError, Contains("SPD(n) needs 1 <= n <= 16"));
  CHECK_RAISES(Manifold::parse("R1xSPD17"), DimensionError,
               Contains("'SPD17'") && Contains("1 <= n <= 16"));
  CHECK_RAISES(Manifold::parse("SPD99999999999"), DimensionError, Contains("1 <= n <= 16"));
  CHECK_RAISES(Manifold::parse("SPD02"), DimensionError, Contains("unknown factor 'SPD02'"));
  CHECK_RAISES(Manifold::parse("SPD"), DimensionError,
               Contains("unknown factor 'SPD'") && Contains("SPD<n> (1 <= n <= 16)"));
  CHECK_RAISES(spd_factor(17), DimensionError, Contains("got SPD17"));
  // 7 x SPD16 is dimension 952; an eighth would pass kMaxDim = 1024.
  CHECK(Manifold::parse("SPD16xSPD16xSPD16xSPD16xSPD16xSPD16xSPD16").dim() == 952);
  CHECK_RAISES(Manifold::parse("SPD16xSPD16xSPD16xSPD16xSPD16xSPD16xSPD16xSPD16"),
               DimensionError, Contains("dimension at most 1024"));
}

TEST_CASE("SPD in products: layout, origin, the maps factor by factor", "[spd][manifold]") {
  const Manifold m = Manifold::parse("R1xR3xSPD3");
  CHECK(m.point_offset(2) == 4);
  CHECK(m.ambient_dim() == 13);
  CHECK(m.tangent_offset(2) == 4);
  CHECK(m.dim() == 10);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(13);
  e[4] = e[8] = e[12] = 1.0;
  CHECK(m.origin() == e);
  std::mt19937_64 rng(25101);
  for (const std::string name : {"R1xSPD2", "R1xR3xSPD3", "S2xSPD2", "SPD2xS3xSPD1xR2"}) {
    const Manifold p = Manifold::parse(name);
    INFO(name);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd g(p.ambient_dim()), h(p.ambient_dim());
      std::normal_distribution<double> normal;
      for (int f = 0; f < p.factor_count(); ++f) {
        const int o = p.point_offset(f), a = p.factor(f).ambient_dim();
        if (p.factor(f).name().starts_with("SPD")) {
          const int n = static_cast<int>(std::lround(std::sqrt(double(a))));
          g.segment(o, a) = flat(random_spd(n, rng, 20.0));
          h.segment(o, a) = flat(random_spd(n, rng, 20.0));
        } else {
          for (int i = 0; i < a; ++i) g[o + i] = normal(rng), h[o + i] = normal(rng);
        }
      }
      g = p.project(g);
      h = p.project(h);
      const Eigen::VectorXd v = random_direction(p.dim(), rng, 1.0);
      CHECK_THAT(dense(p.log(g, p.exp(g, v))), IsNear(v, 1e-11));
      const Eigen::MatrixXd r = p.transport(g, h);
      CHECK_THAT(dense(r * r.transpose()), IsNear(Eigen::MatrixXd::Identity(p.dim(), p.dim()), 1e-13));
      CHECK_THAT(dense(r * p.log(g, h)), IsNear(-p.log(h, g), 1e-9));
      // Factor by factor: the SPD block of a product is the factor's own map.
      for (int f = 0; f < p.factor_count(); ++f) {
        const Manifold one = p.sub(std::vector<int>{f});
        const auto gf = g.segment(p.point_offset(f), one.ambient_dim());
        const auto hf = h.segment(p.point_offset(f), one.ambient_dim());
        CHECK(p.log(g, h).segment(p.tangent_offset(f), one.dim()) == one.log(gf, hf));
      }
      // The prepared maps and the batches are the per-point maps, bit for bit, on any threads.
      const MapsAt<Manifold> at(p, g);
      const Eigen::VectorXd x = p.exp(g, v);
      CHECK(at.log(h) == p.log(g, h));
      CHECK(at.exp(v) == x);
      Eigen::MatrixXd points(p.ambient_dim(), 2), logs(p.dim(), 2), back(p.ambient_dim(), 2);
      points << h, x;
      log_many(p, g, points, logs);
      CHECK(logs.col(0) == p.log(g, h));
      exp_many(p, g, logs, back);
      CHECK(back.col(1) == p.exp(g, logs.col(1)));
    }
  }
}

TEST_CASE("SPD batches: one or two threads, each point the per-point map", "[spd][batch]") {
  std::mt19937_64 rng(25102);
  for (const std::string name : {"SPD2", "SPD3", "SPD5"}) {
    const Manifold m = Manifold::parse(name);
    const int n = static_cast<int>(std::lround(std::sqrt(double(m.ambient_dim()))));
    const Eigen::VectorXd g = flat(random_spd(n, rng, 10.0));
    const Eigen::Index count = 9000;  // more than BatchOptions::kTaskPoints: two tasks at least
    Eigen::MatrixXd v(m.dim(), count), x(m.ambient_dim(), count), x2(m.ambient_dim(), count);
    for (Eigen::Index i = 0; i < count; ++i) v.col(i) = random_direction(m.dim(), rng, 1.0);
    exp_many(m, g, v, x);
    exp_many(m, g, v, x2, BatchOptions{2});
    CHECK(x == x2);
    Eigen::MatrixXd u(m.dim(), count), u2(m.dim(), count);
    log_many(m, g, x, u);
    log_many(m, g, x, u2, BatchOptions{2});
    CHECK(u == u2);
    for (const Eigen::Index i : {Eigen::Index{0}, Eigen::Index{4321}, count - 1}) {
      CHECK(x.col(i) == m.exp(g, v.col(i)));
      CHECK(u.col(i) == m.log(g, x.col(i)));
    }
    CHECK_THAT(dense(u), IsNear(v, 1e-12));
  }
}

TEST_CASE("SPD bad input: a DomainError naming the matrix and what is wrong with it",
          "[spd][errors]") {
  const Manifold m = Manifold::parse("SPD2");
  const Eigen::VectorXd e = m.origin();
  // Not symmetric: the entries and their difference, relative to sqrt(x_ii x_jj).
  CHECK_RAISES(m.check_point(point2(1, 0.5, 0.4, 1), "data"), DomainError,
               Contains("data: [[1, 0.5], [0.40000000000000002, 1]] is not a point of SPD2") &&
                   Contains("not symmetric") && Contains("x_01 = 0.5") &&
                   Contains("x_10 = 0.4") && Contains("differ by 0.1"));
  // Symmetric within 1e-6 of the diagonal: accepted, and its symmetric part used.
  m.check_point(point2(1, 0.5, 0.5 + 1e-7, 1), "data");
  const double mean = 0.5 * (0.5 + (0.5 + 2e-7));
  CHECK(m.project(point2(1, 0.5, 0.5 + 2e-7, 1)) == point2(1, mean, mean, 1));
  // Judged against the diagonal, not the largest entry: badly scaled and asymmetric is refused,
  // badly scaled and symmetric accepted.
  CHECK_RAISES(m.check_point(point2(1e8, 1e-3, 0, 1e-8), "data"), DomainError,
               Contains("not symmetric"));
  m.check_point(point2(1e8, 1e-3, 1e-3, 1e-8), "data");
  // Indefinite, singular: the smallest eigenvalue.
  CHECK_RAISES(m.check_point(point2(1, 2, 2, 1), "data"), DomainError,
               Contains("[[1, 2], [2, 1]] is not a point of SPD2: it is not positive definite: "
                        "its smallest eigenvalue is -1 (largest 3)"));
  CHECK_RAISES(m.check_point(point2(1, 1, 1, 1), "data"), DomainError,
               Contains("not positive definite: its smallest eigenvalue is"));
  CHECK_RAISES(m.check_point(point2(-1, 0, 0, 2), "data"), DomainError,
               Contains("smallest eigenvalue is -1 (largest 2)"));
  CHECK_RAISES(m.check_point(point2(1, std::nan(""), std::nan(""), 1), "data"), DomainError,
               Contains("is not finite"));
  CHECK_RAISES(m.check_point(point2(1, 0, 0, std::numeric_limits<double>::infinity()), "data"),
               DomainError, Contains("is not finite"));
  // Through the maps, in a product, in the engine's entry points.
  CHECK_RAISES(m.log(e, point2(1, 2, 2, 1)), DomainError,
               Contains("SPD2 Log_g: argument x") && Contains("smallest eigenvalue is -1"));
  CHECK_RAISES(m.log(point2(1, 2, 2, 1), e), DomainError, Contains("SPD2 Log_g: base point g"));
  CHECK_RAISES(m.exp(point2(1, 0.3, 0, 1), Eigen::Vector3d::Zero()), DomainError,
               Contains("SPD2 Exp_g: base point g") && Contains("not symmetric"));
  CHECK_RAISES(m.exp(e, Eigen::Vector3d(std::nan(""), 0, 0)), DomainError,
               Contains("SPD2 Exp_g: tangent vector") && Contains("is not finite"));
  CHECK_RAISES(m.exp(e, Eigen::Vector3d(800, 0, 0)), DomainError,
               Contains("leaves the range of doubles") && Contains("[0, 800]"));
  CHECK_RAISES(m.exp(e, Eigen::Vector3d(-1600, 0, 0)), DomainError,
               Contains("leaves the range of doubles"));
  CHECK_RAISES(m.transport(e, point2(0, 0, 0, 1)), DomainError,
               Contains("SPD2 transport: point h"));
  CHECK_RAISES(m.distance(point2(2, 3, 3, 2), e), DomainError,
               Contains("SPD2 distance: point g") && Contains("smallest eigenvalue is -1"));
  CHECK_RAISES(m.action(e, e, point2(1, 0, 0, -1)), DomainError, Contains("SPD2 action: point p"));
  const Manifold p = Manifold::parse("R1xSPD2");
  Eigen::VectorXd bad(5);
  bad << 0.5, 1, 2, 2, 1;
  CHECK_RAISES(p.check_point(bad, "point"), DomainError,
               Contains("smallest eigenvalue is -1") && Contains("(factor 1, SPD2, of R1 x SPD2)"));
  CHECK_RAISES(Gaussian<Manifold>(p, bad, Eigen::Matrix4d::Identity()), DomainError,
               Contains("not positive definite"));
  Eigen::MatrixXd data(5, 3);
  data.col(0) << 0, 1, 0, 0, 1;
  data.col(1) << 1, 2, 0.1, 0.1, 1;
  data.col(2) = bad;
  CHECK_RAISES(mle(p, data), DomainError, Contains("mle: data point 2: ") && Contains("smallest eigenvalue is -1"));
}

TEST_CASE("SPD numerically singular points: refused with the smallest eigenvalue, never NaN",
          "[spd][errors]") {
  const Manifold m = Manifold::parse("SPD2");
  // Condition number 1e17 in a rotated basis: the Cholesky test may pass or fail, the maps refuse
  // it (or answer with finite numbers), never a NaN.
  const double c = std::cos(0.4), s = std::sin(0.4);
  Eigen::Matrix2d q;
  q << c, -s, s, c;
  const Eigen::Matrix2d sm = q * Eigen::Vector2d(1.0, 1e-17).asDiagonal() * q.transpose();
  const Eigen::VectorXd x = flat(0.5 * (sm + sm.transpose()));
  bool refused = false;
  try {
    const Eigen::VectorXd v = m.log(m.origin(), x);
    CHECK(v.allFinite());
  } catch (const DomainError& error) {
    refused = true;
    CHECK_THAT(std::string(error.what()), Contains("smallest eigenvalue"));
  }
  INFO("refused: " << refused);
  CHECK_NOTHROW(m.check_point(flat(Eigen::Vector2d(1.0, 1e-17).asDiagonal().toDenseMatrix()), ""));
}

}  // namespace
}  // namespace riemlab
