// The identities of Table I that test_manifold_properties.cpp and test_product_properties.cpp
// check on their manifolds (two files, so that neither compiler process instantiates every
// manifold: one file of them all took 20 s and 1.1 GB).
//
// Tolerances. The maps are closed forms of O(1) quantities, so away from the cut locus every
// identity holds to a few ulps of the largest coordinate; 1e-12 leaves three orders of margin
// (Euclidean coordinates are drawn N(0, 1), tangent norms up to 3, so ulps are ~1e-15). Right next
// to the antipode of S^2, Log_g recovers the direction of v from (x_x, x_y)/|(x_x, x_y)| where
// |(x_x, x_y)| = sin(pi - |v|): at pi - |v| = 1e-6 the coordinates' rounding (~1e-16) is amplified
// 1e6 times, so identities that go through that direction are checked at 1e-8 there.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab::test::properties {

using std::numbers::pi;

constexpr int kCases = 300;
constexpr double kTolerance = 1e-12;
constexpr double kNearCutLocusTolerance = 1e-8;  // see above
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
template <StaticManifold M>
void check_exp_of_log(const typename M::Point& g, const typename M::Point& x, double tolerance) {
  const typename M::Point back = M::exp(g, M::log(g, x));
  INFO("g = " << format(g) << ", x = " << format(x) << ", Exp_g(Log_g(x)) = " << format(back));
  CHECK(M::distance(back, x) <= tolerance);
}

// Log_g(Exp_g(v)) is v, for v inside the injectivity radius.
template <StaticManifold M>
void check_log_of_exp(const typename M::Point& g, const typename M::Tangent& v, double tolerance) {
  INFO("g = " << format(g) << ", v = " << format(v));
  CHECK_THAT(dense(M::log(g, M::exp(g, v))), IsNear(v, tolerance));
}

// The determinant by Gaussian elimination with partial pivoting: test-side and independent, and
// compiled once (Eigen's LU, at fixed or dynamic size, costs a file about 100 MB of compiler
// memory).
inline double determinant(Eigen::MatrixXd a) {
  const Eigen::Index n = a.rows();
  double det = 1.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index pivot = k;
    for (Eigen::Index i = k + 1; i < n; ++i)
      if (std::abs(a(i, k)) > std::abs(a(pivot, k))) pivot = i;
    if (a(pivot, k) == 0.0) return 0.0;
    if (pivot != k) {
      a.row(k).swap(a.row(pivot));
      det = -det;
    }
    det *= a(k, k);
    for (Eigen::Index i = k + 1; i < n; ++i) {
      const double factor = a(i, k) / a(k, k);
      for (Eigen::Index j = k; j < n; ++j) a(i, j) -= factor * a(k, j);
    }
  }
  return det;
}

// Parallel transport g -> h: a rotation (orthogonal, det +1), inverted by the transport h -> g,
// and it carries the direction to h into minus the direction back to g: R Log_g(h) = -Log_h(g).
// The last two depend on the geodesic's direction, hence `direction_tolerance` (see the header).
template <StaticManifold M>
void check_transport(const typename M::Point& g, const typename M::Point& h, double tolerance,
                     double direction_tolerance) {
  using Mat = typename M::Matrix;
  INFO("g = " << format(g) << ", h = " << format(h));
  const Mat r = M::transport(g, h);
  CHECK_THAT(dense(Mat(r.transpose() * r)), IsNear(Mat::Identity(), tolerance));
  CHECK(determinant(r) == Approx(1.0).margin(tolerance));
  CHECK_THAT(dense(Mat(M::transport(h, g) * r)), IsNear(Mat::Identity(), direction_tolerance));
  CHECK_THAT(dense(r * M::log(g, h)), IsNear(-M::log(h, g), direction_tolerance));
}

template <StaticManifold M>
void check_distance(const typename M::Point& g, const typename M::Point& h, double tolerance) {
  INFO("g = " << format(g) << ", h = " << format(h));
  const double d = M::distance(g, h);
  CHECK(d == Approx(M::distance(h, g)).margin(tolerance));
  CHECK(d == Approx(M::log(g, h).norm()).margin(tolerance));
  CHECK(d >= 0.0);
}

// A_g^h moves g to h, and moves points rigidly (an isometry).
template <StaticManifold M>
void check_action(const typename M::Point& g, const typename M::Point& h,
                  const typename M::Point& p, const typename M::Point& q, double tolerance) {
  INFO("g = " << format(g) << ", h = " << format(h) << ", p = " << format(p) << ", q = " << format(q));
  CHECK(M::distance(M::action(g, h, g), h) <= tolerance);
  CHECK(M::distance(M::action(g, h, p), M::action(g, h, q)) ==
        Approx(M::distance(p, q)).margin(tolerance));
}

// ---- The cases, for one manifold ------------------------------------------------------------

// Random cases (fixed seed).
template <StaticManifold M>
void check_random_cases() {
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

// Zero and tiny (1e-8) tangent vectors.
template <StaticManifold M>
void check_zero_and_tiny_cases() {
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

// Log_g(Exp_g(v)) = v right next to each factor's injectivity radius.
template <StaticManifold M>
void check_near_injectivity_radius() {
  // Each sphere factor gets |v| = radius - 1e-6 (S^2: pi - 1e-6, next to the antipode; S^3:
  // pi/2 - 1e-6), each Euclidean factor |v| = 3.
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

}  // namespace riemlab::test::properties
