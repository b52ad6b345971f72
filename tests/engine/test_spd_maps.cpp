// The maps of Table I on SPD(n), the affine-invariant metric (docs/conventions.md, "SPD(n)"),
// over many random cases for n = 1 ... 16:
//   - Exp and Log against their closed forms written out (spd_cases.hpp), inverse of each other;
//   - the coordinates orthonormal for <U, V>_g = tr(g^-1 U g^-1 V) (the derivative of Exp);
//   - |Log_g(x)| the distance, symmetric, invariant under congruence W x W^T and inversion;
//   - the action: A_g^h(g) = h, an isometry, and eqs. (1)-(2) through it;
//   - parallel transport: orthogonal with determinant 1, R Log_g(h) = -Log_h(g), back and forth
//     the identity, and in ambient form U -> E U E^T with E = (h g^-1)^1/2;
//   - zero and tiny tangent vectors;
//   - near-singular and badly scaled points (condition numbers to 1e8, scales 1e-8 to 1e8,
//     diagonal ones with eigenvalues from 1e-8 to 1e8).
#include <catch2/catch.hpp>

#include <cmath>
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

const std::vector<int> kSizes = {1, 2, 3, 4, 6, 16};

int cases_for(int n) { return n <= 3 ? 300 : n <= 6 ? 100 : 20; }

// "SPD<n>" by appends (GCC 12's false -Wstringop-overflow on a literal + std::to_string).
Manifold spd(int n) {
  std::string name = "SPD";
  name += std::to_string(n);
  return Manifold::parse(name);
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST_CASE("SPD(n): Exp and Log are their closed forms and inverse to each other", "[spd][maps]") {
  std::mt19937_64 rng(25001);
  for (const int n : kSizes) {
    const Manifold m = spd(n);
    for (int trial = 0; trial < cases_for(n); ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd g = random_spd(n, rng, 30.0, 0.5), h = random_spd(n, rng, 30.0, 2.0);
      const Eigen::VectorXd u = random_direction(m.dim(), rng, 3.0 * (trial + 1.0) / cases_for(n));
      const Eigen::VectorXd x = m.exp(flat(g), u);
      CHECK(relative_difference(matrix(x), exp_reference(g, u)) < 1e-12);
      CHECK(matrix(x) == matrix(x).transpose());  // exactly symmetric
      m.check_point(x, "Exp_g(u)");
      CHECK_THAT(dense(m.log(flat(g), x)), IsNear(u, 1e-11));
      const Eigen::VectorXd v = m.log(flat(g), flat(h));
      CHECK_THAT(dense(v), IsNear(log_reference(g, h), 1e-11));
      CHECK(relative_difference(matrix(m.exp(flat(g), v)), h) < 1e-12);
    }
  }
}

// The ambient tangent of u at g is d/dt Exp_g(t u) at t = 0 (central differences, error ~1e-10).
Eigen::MatrixXd ambient_tangent(const Manifold& m, const Eigen::VectorXd& g,
                                const Eigen::VectorXd& u) {
  const double t = 1e-5;
  return (matrix(m.exp(g, t * u)) - matrix(m.exp(g, -t * u))) / (2.0 * t);
}

TEST_CASE("SPD(n): the tangent coordinates are orthonormal for the affine-invariant metric",
          "[spd][maps][metric]") {
  std::mt19937_64 rng(25002);
  for (const int n : {1, 2, 3, 5}) {
    const Manifold m = spd(n);
    for (int trial = 0; trial < 30; ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd g = random_spd(n, rng, 20.0, 3.0);
      const Eigen::MatrixXd gi = function_of(g, [](double l) { return 1.0 / l; });
      std::vector<Eigen::MatrixXd> basis;
      for (int k = 0; k < m.dim(); ++k)
        basis.push_back(ambient_tangent(m, flat(g), Eigen::VectorXd::Unit(m.dim(), k)));
      Eigen::MatrixXd gram(m.dim(), m.dim());
      for (int a = 0; a < m.dim(); ++a)
        for (int b = 0; b < m.dim(); ++b) gram(a, b) = (gi * basis[a] * gi * basis[b]).trace();
      CHECK_THAT(dense(gram), IsNear(Eigen::MatrixXd::Identity(m.dim(), m.dim()), 1e-8));
      // The basis at g is g^1/2 E_k g^1/2 (E_k the unit symmetric matrices, Mandel order).
      const Eigen::MatrixXd r = sqrtm(g);
      for (int k = 0; k < m.dim(); ++k)
        CHECK_THAT(dense(basis[k]), IsNear(r * unmandel(Eigen::VectorXd::Unit(m.dim(), k), n) * r,
                                           1e-8 * g.norm()));
    }
  }
}

TEST_CASE("SPD(n): the distance is |Log|, symmetric, invariant under congruence and inversion",
          "[spd][maps][distance]") {
  std::mt19937_64 rng(25003);
  std::normal_distribution<double> normal;
  for (const int n : kSizes) {
    const Manifold m = spd(n);
    for (int trial = 0; trial < cases_for(n); ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd g = random_spd(n, rng, 50.0), h = random_spd(n, rng, 50.0, 0.3);
      const double d = m.distance(flat(g), flat(h));
      const double tol = 1e-12 * std::max(1.0, d);
      CHECK(d == Approx(m.log(flat(g), flat(h)).norm()).margin(tol));
      CHECK(d == Approx(m.log(flat(h), flat(g)).norm()).margin(tol));
      CHECK(d == Approx(m.distance(flat(h), flat(g))).margin(tol));
      // ||logm(g^-1/2 h g^-1/2)||_F, the eigenvalues written out.
      const Eigen::MatrixXd w = inverse_sqrtm(g);
      CHECK(d == Approx(logm(w * h * w).norm()).margin(tol));
      // Congruence by any invertible W (here well conditioned) and inversion are isometries.
      Eigen::MatrixXd c(n, n);
      for (double& v : c.reshaped()) v = normal(rng);
      c += 3.0 * Eigen::MatrixXd::Identity(n, n);
      const Eigen::MatrixXd cg = c * g * c.transpose(), ch = c * h * c.transpose();
      const double kappa = condition(cg) * condition(ch);
      CHECK(m.distance(flat(0.5 * (cg + cg.transpose())), flat(0.5 * (ch + ch.transpose()))) ==
            Approx(d).margin(tolerance(kappa) * std::max(1.0, d)));
      const auto inverse = [](double l) { return 1.0 / l; };
      CHECK(m.distance(flat(function_of(g, inverse)), flat(function_of(h, inverse))) ==
            Approx(d).margin(tol));
      // g^-1/2 g g^-1/2 is I to within the rounding of the whitening, about kappa(g) eps.
      CHECK(m.distance(flat(g), flat(g)) <= tolerance(condition(g)));
    }
  }
}

TEST_CASE("SPD(n): the action takes g to h isometrically and gives eqs. (1)-(2)",
          "[spd][maps][action]") {
  std::mt19937_64 rng(25004);
  for (const int n : kSizes) {
    const Manifold m = spd(n);
    const Eigen::VectorXd e = m.origin();
    CHECK(matrix(e) == Eigen::MatrixXd::Identity(n, n));
    for (int trial = 0; trial < cases_for(n); ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::VectorXd g = flat(random_spd(n, rng)), h = flat(random_spd(n, rng)),
                            p = flat(random_spd(n, rng)), q = flat(random_spd(n, rng));
      CHECK(relative_difference(matrix(m.action(g, h, g)), matrix(h)) < 1e-12);
      CHECK(m.distance(m.action(g, h, p), m.action(g, h, q)) ==
            Approx(m.distance(p, q)).margin(1e-11));
      CHECK(m.distance(m.action(g, h, p), h) == Approx(m.distance(p, g)).margin(1e-11));
      const Eigen::VectorXd u = random_direction(m.dim(), rng, 1.5);
      CHECK(relative_difference(matrix(m.exp(g, u)), matrix(m.action(e, g, m.exp(e, u)))) <
            1e-12);                                                                // eq. (1)
      CHECK_THAT(dense(m.log(g, p)), IsNear(m.log(e, m.action(g, e, p)), 1e-11));  // eq. (2)
      // At the origin the maps are expm and logm of the matrix itself.
      CHECK_THAT(dense(m.log(e, p)), IsNear(mandel(logm(matrix(p))), 1e-12));
    }
  }
}

TEST_CASE("SPD(n): parallel transport is an isometry along the geodesic", "[spd][maps][transport]") {
  std::mt19937_64 rng(25005);
  for (const int n : kSizes) {
    const Manifold m = spd(n);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(m.dim(), m.dim());
    for (int trial = 0; trial < cases_for(n); ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd gm = random_spd(n, rng, 30.0), hm = random_spd(n, rng, 30.0, 4.0);
      const Eigen::VectorXd g = flat(gm), h = flat(hm);
      const Eigen::MatrixXd r = m.transport(g, h);
      CHECK_THAT(dense(r * r.transpose()), IsNear(identity, 1e-13));
      if (n <= 6) CHECK(determinant(r) == Approx(1.0).margin(1e-12));
      CHECK_THAT(dense(r * m.log(g, h)), IsNear(-m.log(h, g), 1e-10));
      CHECK_THAT(dense(m.transport(h, g) * r), IsNear(identity, 1e-11));
      CHECK_THAT(dense(m.transport(g, g)), IsNear(identity, tolerance(condition(gm))));
      // Ambient form: U at g goes to E U E^T at h, E = (h g^-1)^1/2 = g^1/2 (g^-1/2 h g^-1/2)^1/2
      // g^-1/2; the coordinates of a tangent U at p are mandel(p^-1/2 U p^-1/2).
      const Eigen::MatrixXd gr = sqrtm(gm), gw = inverse_sqrtm(gm), hw = inverse_sqrtm(hm);
      const Eigen::MatrixXd e = gr * sqrtm(gw * hm * gw) * gw;
      const Eigen::VectorXd v = random_direction(m.dim(), rng, 1.0);
      const Eigen::MatrixXd ambient = gr * unmandel(v, n) * gr;
      CHECK_THAT(dense(r * v), IsNear(mandel(hw * (e * ambient * e.transpose()) * hw), 1e-10));
    }
  }
}

TEST_CASE("SPD(n): zero and tiny tangent vectors", "[spd][maps][edge]") {
  std::mt19937_64 rng(25006);
  for (const int n : kSizes) {
    const Manifold m = spd(n);
    for (int trial = 0; trial < cases_for(n) / 3; ++trial) {
      INFO("SPD" << n << ", trial " << trial);
      const Eigen::MatrixXd gm = random_spd(n, rng, 10.0, 7.0);
      const Eigen::VectorXd g = flat(gm);
      CHECK(relative_difference(matrix(m.exp(g, Eigen::VectorXd::Zero(m.dim()))), gm) < 1e-14);
      CHECK_THAT(dense(m.log(g, g)), IsNear(Eigen::VectorXd::Zero(m.dim()), 1e-14));
      // A step of 1e-8 comes back to within the rounding of the point it was added to, and is
      // to first order g + g^1/2 W g^1/2.
      const Eigen::VectorXd tiny = random_direction(m.dim(), rng, 1e-8);
      const Eigen::VectorXd x = m.exp(g, tiny);
      CHECK_THAT(dense(m.log(g, x)), IsNear(tiny, 1e-14));
      const Eigen::MatrixXd r = sqrtm(gm);
      CHECK(relative_difference(matrix(x), gm + r * unmandel(tiny, n) * r) < tolerance(10.0));
    }
  }
}

TEST_CASE("SPD(n): near-singular and badly scaled points", "[spd][maps][conditioning]") {
  std::mt19937_64 rng(25007);
  std::uniform_real_distribution<double> exponent(-8.0, 8.0);
  for (const int n : {2, 3, 5}) {
    const Manifold m = spd(n);
    for (const double kappa : {1e4, 1e6, 1e8}) {
      for (int trial = 0; trial < 100; ++trial) {
        INFO("SPD" << n << ", condition " << kappa << ", trial " << trial);
        const double scale = std::pow(10.0, exponent(rng));
        const Eigen::MatrixXd gm = random_spd(n, rng, kappa, scale);
        const Eigen::VectorXd g = flat(gm);
        // x near g: the error is about kappa(g) eps.
        const Eigen::VectorXd u = random_direction(m.dim(), rng, 2.0 * (trial + 1) / 100.0);
        const Eigen::VectorXd x = m.exp(g, u);
        m.check_point(x, "Exp_g(u)");
        CHECK_THAT(dense(m.log(g, x)), IsNear(u, tolerance(kappa)));
        CHECK(m.distance(g, x) == Approx(u.norm()).margin(tolerance(kappa)));
        const Eigen::MatrixXd r = m.transport(g, x);
        CHECK_THAT(dense(r * r.transpose()),
                   IsNear(Eigen::MatrixXd::Identity(m.dim(), m.dim()), 1e-13));
        CHECK_THAT(dense(r * u), IsNear(-m.log(x, g), tolerance(kappa)));
        // Scaling both points changes nothing (the metric is invariant under x -> c x).
        const double c = std::pow(10.0, exponent(rng));
        CHECK_THAT(dense(m.log(c * g, c * x)), IsNear(u, tolerance(kappa)));
        // Two points far apart, each of condition sqrt(kappa): g^-1/2 h g^-1/2 has condition up
        // to kappa.
        const Eigen::MatrixXd am = random_spd(n, rng, std::sqrt(kappa), scale);
        const Eigen::MatrixXd bm = random_spd(n, rng, std::sqrt(kappa), scale * c);
        const Eigen::VectorXd v = m.log(flat(am), flat(bm));
        CHECK(m.distance(m.exp(flat(am), v), flat(bm)) <= tolerance(kappa));
        CHECK(m.distance(flat(am), flat(bm)) ==
              Approx(m.distance(flat(bm), flat(am))).margin(tolerance(kappa)));
      }
    }
    // Diagonal points with eigenvalues from 1e-8 to 1e8 (condition 1e16): the logarithms of the
    // ratios, to rounding.
    for (int trial = 0; trial < 100; ++trial) {
      Eigen::VectorXd a(n), b(n);
      for (int i = 0; i < n; ++i) a[i] = std::pow(10.0, exponent(rng)), b[i] = std::pow(10.0, exponent(rng));
      const Eigen::VectorXd g = flat(a.asDiagonal().toDenseMatrix());
      const Eigen::VectorXd h = flat(b.asDiagonal().toDenseMatrix());
      Eigen::VectorXd expected = Eigen::VectorXd::Zero(m.dim());
      for (int i = 0; i < n; ++i) expected[i] = std::log(b[i] / a[i]);
      INFO("SPD" << n << ", g = " << format(a) << ", h = " << format(b));
      CHECK_THAT(dense(m.log(g, h)), IsNear(expected, 1e-13));
      CHECK(relative_difference(matrix(m.exp(g, expected)), matrix(h)) < 1e-14);
      CHECK(m.distance(g, h) == Approx(expected.norm()).margin(1e-13));
    }
  }
}

TEST_CASE("SPD(1) is the positive reals with d(a, b) = |log(b / a)|", "[spd][maps]") {
  const Manifold m = spd(1);
  CHECK(m.dim() == 1);
  CHECK(m.ambient_dim() == 1);
  for (const double a : {1e-8, 0.3, 1.0, 7.0, 1e8})
    for (const double b : {1e-6, 0.5, 2.0, 1e7}) {
      const Eigen::VectorXd g = Eigen::VectorXd::Constant(1, a), h = Eigen::VectorXd::Constant(1, b);
      CHECK(m.log(g, h)[0] == Approx(std::log(b / a)).margin(1e-14));
      CHECK(m.exp(g, Eigen::VectorXd::Constant(1, 0.7))[0] == Approx(a * std::exp(0.7)).epsilon(1e-15));
      CHECK(m.transport(g, h)(0, 0) == Approx(1.0).margin(1e-15));
      CHECK(m.action(g, h, Eigen::VectorXd::Constant(1, 3.0))[0] == Approx(3.0 * b / a).epsilon(1e-15));
    }
}

}  // namespace
}  // namespace riemlab
