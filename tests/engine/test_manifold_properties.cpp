// Property tests of the maps of Table I on every manifold, products included, over many random
// cases (fixed seed) and in the edge regimes: zero and tiny (1e-8) tangent vectors, near the
// antipode (the cut locus of S^2; for S^3 the injectivity radius pi/2 and dot(g, h) < 0 pairs),
// and at and near both poles of S^2, where R_e^g degenerates (docs/conventions.md).
// The identities and their tolerances: manifold_properties.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/manifold_properties.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab {
namespace {

using namespace test::properties;
using test::dense;
using test::IsNear;

// ---- Random and edge cases on the spheres, R^3, R^1 x S^2 and a nested product ---------------
// (test_product_properties.cpp: the same on the pose products.)

TEMPLATE_TEST_CASE("Table I identities hold on random cases", "[properties][random]", S2, S3, R3,
                   R1xS2, Nested) {
  check_random_cases<TestType>();
}

TEMPLATE_TEST_CASE("Table I identities hold for zero and tiny (1e-8) tangent vectors",
                   "[properties][edge]", S2, S3, R3, R1xS2, Nested) {
  check_zero_and_tiny_cases<TestType>();
}

TEMPLATE_TEST_CASE("Log_g(Exp_g(v)) = v right next to each factor's injectivity radius",
                   "[properties][edge]", S2, S3, R1xS2, Nested) {
  check_near_injectivity_radius<TestType>();
}

// ---- S^2: the cut locus and the poles -----------------------------------------------------

TEST_CASE("S2 near the antipode: round trips and transport", "[properties][edge][S2]") {
  std::mt19937_64 rng(20170104);
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k);
    const S2::Point g = test::random_point<S2>(rng);
    const S2::Point x = S2::exp(g, test::random_tangent_of_norm<S2>(rng, pi - 1e-6));
    CHECK(S2::distance(g, x) == Approx(pi - 1e-6).margin(kTolerance));
    check_exp_of_log<S2>(g, x, kTolerance);
    check_transport<S2>(g, x, kTolerance, kNearCutLocusTolerance);
    check_distance<S2>(g, x, kTolerance);
  }
}

TEST_CASE("S2 Log at the antipode throws DomainError, just inside kCutLocusTolerance",
          "[properties][edge][S2]") {
  std::mt19937_64 rng(20170105);
  CHECK_THROWS_AS(S2::log(S2::origin(), -S2::origin()), DomainError);
  CHECK_THROWS_AS(S2::log(-S2::origin(), S2::origin()), DomainError);
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k);
    const S2::Point g = test::random_point<S2>(rng);
    CHECK_THROWS_AS(S2::log(g, S2::Point(-g)), DomainError);
    const S2::Tangent direction = test::random_tangent_of_norm<S2>(rng, 1.0);
    // Half the tolerance from the antipode: inside the cut-locus band, so it throws.
    const S2::Point inside = S2::exp(g, (pi - 0.5 * kCutLocusTolerance) * direction);
    CHECK_THROWS_AS(S2::log(g, inside), DomainError);
    // A hundred times the tolerance away: a valid logarithm of length pi - 1e-10.
    const S2::Point outside = S2::exp(g, (pi - 100 * kCutLocusTolerance) * direction);
    CHECK(S2::log(g, outside).norm() == Approx(pi - 100 * kCutLocusTolerance).margin(kTolerance));
    // The distance is defined everywhere, also at the antipode.
    CHECK(S2::distance(g, S2::Point(-g)) == Approx(pi).margin(kTolerance));
  }
}

// Base points at which R_e^g is computed from nearly degenerate numbers.
std::vector<S2::Point> polar_base_points() {
  std::vector<S2::Point> points = {S2::origin(), -S2::origin()};
  for (const double sign : {1.0, -1.0}) {
    // z = +-(1 - 1e-12): |(x, y)| = sqrt(2e-12) ~ 1.4e-6, in several directions.
    const double z = sign * (1.0 - 1e-12);
    const double s = std::sqrt((1.0 - z) * (1.0 + z));
    for (int a = 0; a < 8; ++a) {
      const double angle = 2.0 * pi * a / 8.0 + 0.1;
      points.emplace_back(s * std::cos(angle), s * std::sin(angle), z);
    }
    // Tiny x and y, where |(x, y)| underflows any cancellation-prone formula.
    points.emplace_back(1e-20, 0.0, sign);
    points.emplace_back(0.0, -1e-20, sign);
    points.emplace_back(3e-17, -4e-17, sign);
    points.emplace_back(-1e-300, 1e-300, sign);
  }
  return points;
}

TEST_CASE("S2 at and near the poles: R_e^g is a rotation taking e to g", "[properties][edge][S2]") {
  for (const S2::Point& g : polar_base_points()) {
    INFO("g = " << format(g));
    const S2::Rotation r = S2::rotation_from_origin(g);
    CHECK_THAT(dense(S2::Rotation(r.transpose() * r)), IsNear(S2::Rotation::Identity(), kTolerance));
    CHECK(determinant(r) == Approx(1.0).margin(kTolerance));
    CHECK_THAT(dense(r * S2::origin()), IsNear(g, kTolerance));
    // The tangent basis R_e^g B2 (eq. 5) is orthonormal and orthogonal to g.
    const S2::Basis b = S2::tangent_basis(g);
    CHECK_THAT(dense(Eigen::Matrix2d(b.transpose() * b)), IsNear(Eigen::Matrix2d::Identity(), kTolerance));
    CHECK_THAT(dense(b.transpose() * g), IsNear(Eigen::Vector2d::Zero(), kTolerance));
  }
  // At exactly -e the engine's fixed choice is the rotation by pi about x (docs/conventions.md).
  Eigen::Matrix3d about_x;
  about_x << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  CHECK_THAT(dense(S2::rotation_from_origin(-S2::origin())), IsNear(about_x, 0.0));
}

TEST_CASE("S2 at and near the poles: Table I identities hold", "[properties][edge][S2]") {
  std::mt19937_64 rng(20170106);
  for (const S2::Point& g : polar_base_points()) {
    INFO("base point g = " << format(g));
    for (int k = 0; k < 40; ++k) {
      INFO("case " << k);
      const S2::Point h = test::random_point<S2>(rng);
      const S2::Tangent v = test::random_tangent<S2>(rng, 0.95 * pi);
      check_exp_of_log<S2>(g, h, kTolerance);
      check_log_of_exp<S2>(g, v, kTolerance);
      check_transport<S2>(g, h, kTolerance, kTolerance);
      check_transport<S2>(h, g, kTolerance, kTolerance);
      check_distance<S2>(g, h, kTolerance);
    }
    // And between two polar base points (both near the same pole, or at opposite poles minus
    // the antipodal pairs, which have no transport).
    for (const S2::Point& h : polar_base_points())
      if (S2::distance(g, h) < pi - 1e-3) check_transport<S2>(g, h, kTolerance, kTolerance);
  }
}

// ---- S^3: the sign of a quaternion and the radius pi/2 ------------------------------------

TEST_CASE("S3: dot(g, x) < 0 pairs, Log_g(x) = Log_g(-x) and the transport stays proper",
          "[properties][edge][S3]") {
  std::mt19937_64 rng(20170107);
  int negative = 0;
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k);
    const S3::Point g = test::random_point<S3>(rng);
    S3::Point x = test::random_point<S3>(rng);
    if (g.dot(x) > 0.0) x = -x;  // every case on the negative side
    negative += g.dot(x) < 0.0;
    const S3::Tangent v = S3::log(g, x);
    CHECK_THAT(dense(S3::log(g, S3::Point(-x))), IsNear(v, kTolerance));
    CHECK(v.norm() <= pi / 2 + kTolerance);
    // Exp_g(Log_g(x)) lands on -x exactly as a quaternion: the geodesic aims at -x.
    CHECK_THAT(dense(S3::exp(g, v)), IsNear(-x, kTolerance));
    // The transport to x equals the transport to -x, a proper rotation.
    CHECK_THAT(dense(S3::transport(g, x)), IsNear(S3::transport(g, S3::Point(-x)), kTolerance));
    check_transport<S3>(g, x, kTolerance, kTolerance);
    check_distance<S3>(g, x, kTolerance);
  }
  CHECK(negative == kCases);
  // The antipodal quaternion is the same rotation: Log_g(-g) = 0.
  const S3::Point g = test::random_point<S3>(rng);
  CHECK_THAT(dense(S3::log(g, S3::Point(-g))), IsNear(S3::Tangent::Zero(), kTolerance));
}

TEST_CASE("S3 around |v| = pi/2: below it Log inverts Exp, above it Log takes the short way",
          "[properties][edge][S3]") {
  std::mt19937_64 rng(20170108);
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k);
    const S3::Point g = test::random_point<S3>(rng);
    const S3::Tangent u = test::random_tangent_of_norm<S3>(rng, 1.0);
    // Just below: w = cos|v| = 1e-6 > 0, an ordinary case for the atan2 logarithm.
    check_log_of_exp<S3>(g, S3::Tangent((pi / 2 - 1e-6) * u), kTolerance);
    // Just above: Exp_g(v) has w < 0; the acos* logarithm returns the same rotation the short
    // way round, v - pi u (length pi/2 - 1e-6, opposite direction).
    const S3::Tangent above = (pi / 2 + 1e-6) * u;
    CHECK_THAT(dense(S3::log(g, S3::exp(g, above))), IsNear(above - pi * u, kTolerance));
    // Exactly a rotation by pi (w = 0): either direction is valid, the length is pi/2.
    CHECK(S3::log(g, S3::exp(g, (pi / 2) * u)).norm() == Approx(pi / 2).margin(kTolerance));
  }
}

}  // namespace
}  // namespace riemlab
