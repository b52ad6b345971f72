// Property tests of the maps of Table I on every manifold, products included, over many random
// cases (fixed seed) and in the edge regimes: zero and tiny (1e-8) tangent vectors, near the
// antipode (the cut locus of S^2; for S^3 the injectivity radius pi/2 and dot(g, h) < 0 pairs),
// and at and near both poles of S^2, where R_e^g degenerates (NOTES.md).
//
// Tolerances. The maps are closed forms of O(1) quantities, so away from the cut locus every
// identity holds to a few ulps of the largest coordinate; 1e-12 leaves three orders of margin
// (Euclidean coordinates are drawn N(0, 1), tangent norms up to 3, so ulps are ~1e-15). Right next
// to the antipode of S^2, Log_g recovers the direction of v from (x_x, x_y)/|(x_x, x_y)| where
// |(x_x, x_y)| = sin(pi - |v|): at pi - |v| = 1e-6 the coordinates' rounding (~1e-16) is amplified
// 1e6 times, so identities that go through that direction are checked at 1e-8 there.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab {
namespace {

using test::dense;
using test::IsNear;
using std::numbers::pi;

constexpr int kCases = 300;
constexpr double kTolerance = 1e-12;
constexpr double kNearCutLocusTolerance = 1e-8;  // see the header comment
// At |v| = 1e-8 Log can recover v only to the rounding of the point's coordinates (~1e-16 each):
// the check is absolute, 1e-14, i.e. a relative 1e-6 that still catches a wrong first-order term.
constexpr double kTinyTolerance = 1e-14;

using R1xS2 = Product<R1, S2>;
using S2xS2 = Product<S2, S2>;
using R3xS3 = Product<R3, S3>;
using Bimanual = Product<R3, S3, R3, S3>;  // two end-effector poses (Fig. 8)
using Nested = Product<Product<R1, S2>, S3>;

// ---- The identities, for one set of inputs ------------------------------------------------

// Exp_g(Log_g(x)) is x (for S^3 up to sign: it is -x when dot(g, x) < 0, the same rotation;
// M::distance is sign-blind there and exact elsewhere).
template <Manifold M>
void check_exp_of_log(const typename M::Point& g, const typename M::Point& x, double tolerance) {
  const typename M::Point back = M::exp(g, M::log(g, x));
  INFO("g = " << format(g) << ", x = " << format(x) << ", Exp_g(Log_g(x)) = " << format(back));
  CHECK(M::distance(back, x) <= tolerance);
}

// Log_g(Exp_g(v)) is v, for v inside the injectivity radius.
template <Manifold M>
void check_log_of_exp(const typename M::Point& g, const typename M::Tangent& v, double tolerance) {
  INFO("g = " << format(g) << ", v = " << format(v));
  CHECK_THAT(dense(M::log(g, M::exp(g, v))), IsNear(v, tolerance));
}

// Parallel transport g -> h: a rotation (orthogonal, det +1), inverted by the transport h -> g,
// and it carries the direction to h into minus the direction back to g: R Log_g(h) = -Log_h(g).
// The last two depend on the geodesic's direction, hence `direction_tolerance` (see the header).
template <Manifold M>
void check_transport(const typename M::Point& g, const typename M::Point& h, double tolerance,
                     double direction_tolerance) {
  using Mat = typename M::Matrix;
  INFO("g = " << format(g) << ", h = " << format(h));
  const Mat r = M::transport(g, h);
  CHECK_THAT(dense(Mat(r.transpose() * r)), IsNear(Mat::Identity(), tolerance));
  // (At dynamic size: one LU for every manifold, rather than one per matrix size to compile.)
  CHECK(Eigen::MatrixXd(r).determinant() == Approx(1.0).margin(tolerance));
  CHECK_THAT(dense(Mat(M::transport(h, g) * r)), IsNear(Mat::Identity(), direction_tolerance));
  CHECK_THAT(dense(r * M::log(g, h)), IsNear(-M::log(h, g), direction_tolerance));
}

template <Manifold M>
void check_distance(const typename M::Point& g, const typename M::Point& h, double tolerance) {
  INFO("g = " << format(g) << ", h = " << format(h));
  const double d = M::distance(g, h);
  CHECK(d == Approx(M::distance(h, g)).margin(tolerance));
  CHECK(d == Approx(M::log(g, h).norm()).margin(tolerance));
  CHECK(d >= 0.0);
}

// A_g^h moves g to h, and moves points rigidly (an isometry).
template <Manifold M>
void check_action(const typename M::Point& g, const typename M::Point& h,
                  const typename M::Point& p, const typename M::Point& q, double tolerance) {
  INFO("g = " << format(g) << ", h = " << format(h) << ", p = " << format(p) << ", q = " << format(q));
  CHECK(M::distance(M::action(g, h, g), h) <= tolerance);
  CHECK(M::distance(M::action(g, h, p), M::action(g, h, q)) ==
        Approx(M::distance(p, q)).margin(tolerance));
}

// ---- Random cases, every manifold ---------------------------------------------------------

TEMPLATE_TEST_CASE("Table I identities hold on random cases", "[properties][random]", S2, S3, R3,
                   R1xS2, S2xS2, R3xS3, Bimanual, Nested) {
  using M = TestType;
  std::mt19937_64 rng(20170101);
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k << " on " << M::name());
    const typename M::Point g = test::random_point<M>(rng);
    const typename M::Point h = test::random_point<M>(rng);
    const typename M::Point p = test::random_point<M>(rng);
    // 0.95 of the injectivity radius: a case next to the cut locus is tested separately below.
    const typename M::Tangent v = test::random_tangent_inside<M>(rng, 0.95);
    check_exp_of_log<M>(g, h, kTolerance);
    check_log_of_exp<M>(g, v, kTolerance);
    check_transport<M>(g, h, kTolerance, kTolerance);
    check_distance<M>(g, h, kTolerance);
    check_action<M>(g, h, p, M::exp(g, v), kTolerance);
  }
}

TEMPLATE_TEST_CASE("Table I identities hold for zero and tiny (1e-8) tangent vectors",
                   "[properties][edge]", S2, S3, R3, R1xS2, S2xS2, R3xS3, Bimanual, Nested) {
  using M = TestType;
  using Mat = typename M::Matrix;
  std::mt19937_64 rng(20170102);
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k << " on " << M::name());
    const typename M::Point g = test::random_point<M>(rng);
    // Zero: Exp_g(0) = g, Log_g(g) = 0, the transport g -> g is the identity.
    CHECK_THAT(dense(M::exp(g, M::Tangent::Zero())), IsNear(g, kTinyTolerance));
    CHECK_THAT(dense(M::log(g, g)), IsNear(M::Tangent::Zero(), kTinyTolerance));
    CHECK_THAT(dense(M::transport(g, g)), IsNear(Mat::Identity(), kTinyTolerance));
    CHECK(M::distance(g, g) <= kTinyTolerance);
    // Tiny: |v| = 1e-8, where sin|v|/|v| and acos lose digits if taken literally.
    const typename M::Tangent v = test::random_tangent_of_norm<M>(rng, 1e-8);
    const typename M::Point x = M::exp(g, v);
    check_log_of_exp<M>(g, v, kTinyTolerance);
    check_exp_of_log<M>(g, x, kTinyTolerance);
    CHECK(M::distance(g, x) == Approx(1e-8).margin(kTinyTolerance));
    check_transport<M>(g, x, kTolerance, kTinyTolerance);
    if constexpr (std::is_same_v<M, S2> || std::is_same_v<M, S3>) {
      // Over a distance of 1e-8 the transport barely moves a vector in ambient coordinates:
      // B_x R = B_g + O(1e-8). (R itself need not be near I: the bases R_e^g B2 of S^2 twist
      // against each other by O(|v| / sin(angle from e)), large near the south pole.)
      CHECK_THAT(dense(M::tangent_basis(x) * M::transport(g, x)), IsNear(M::tangent_basis(g), 1e-7));
    }
  }
}

TEMPLATE_TEST_CASE("Log_g(Exp_g(v)) = v right next to each factor's injectivity radius",
                   "[properties][edge]", S2, S3, R1xS2, S2xS2, R3xS3, Bimanual, Nested) {
  // Each sphere factor gets |v| = radius - 1e-6 (S^2: pi - 1e-6, next to the antipode; S^3:
  // pi/2 - 1e-6), each Euclidean factor |v| = 3.
  using M = TestType;
  std::mt19937_64 rng(20170103);
  for (int k = 0; k < kCases; ++k) {
    INFO("case " << k << " on " << M::name());
    const typename M::Point g = test::random_point<M>(rng);
    typename M::Tangent v = test::random_tangent_inside<M>(rng, 1.0);
    // Rescale every factor's part to its edge length.
    auto rescale = [&](auto& part, double radius) {
      part = (std::isinf(radius) ? 3.0 : radius - 1e-6) * part.normalized();
    };
    if constexpr (test::IsProduct<M>::value) {
      // Factors of nested products are rescaled as a whole, to the smallest radius inside them.
      M::for_each_factor([&](auto i) {
        constexpr std::size_t I = decltype(i)::value;
        using F = typename M::template Factor<I>;
        typename F::Tangent part = M::template tangent<I>(v);
        rescale(part, test::injectivity_radius<F>());
        M::template tangent<I>(v) = part;
      });
    } else {
      rescale(v, test::injectivity_radius<M>());
    }
    check_log_of_exp<M>(g, v, kNearCutLocusTolerance);
    check_exp_of_log<M>(g, M::exp(g, v), kTolerance);  // Exp is well conditioned there
  }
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
    CHECK(r.determinant() == Approx(1.0).margin(kTolerance));
    CHECK_THAT(dense(r * S2::origin()), IsNear(g, kTolerance));
    // The tangent basis R_e^g B2 (eq. 5) is orthonormal and orthogonal to g.
    const S2::Basis b = S2::tangent_basis(g);
    CHECK_THAT(dense(Eigen::Matrix2d(b.transpose() * b)), IsNear(Eigen::Matrix2d::Identity(), kTolerance));
    CHECK_THAT(dense(b.transpose() * g), IsNear(Eigen::Vector2d::Zero(), kTolerance));
  }
  // At exactly -e the engine's fixed choice is the rotation by pi about x (NOTES.md).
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
