// Fast double-precision angle, sine and cosine for the sphere maps' hot paths.
//
// Log on S^2 and S^3 needs one atan2 per point and Exp one sine and one cosine; glibc 2.36 spends
// about 30 ns on an atan2 and 20 ns on a sine-cosine pair, more than everything else in the map
// together. The functions here are plain C++ (no intrinsics, no memory tables) and stay within a
// few units in the last place of the exact result:
//
//   upper_angle(y, x)  atan2(y, x) for y >= 0: the reduction t -> c + atan((t - c)/(1 + t c))
//                      with c = k/8 leaves |u| <= 1/16, where the Taylor series of atan to u^13
//                      has relative truncation error below (1/16)^14 / 15 = 9e-19. The division
//                      and the reduction add at most ~2 ulp; the result is within ~3 ulp
//                      (6.7e-16 relative) of the exact angle.
//   sin_cos(x)         sin(x), cos(x) for |x| <= 13: r = x - k pi/2 by Cody-Waite reduction with
//                      pi/2 = P1 + P2 + P3 (P1, P2 of 48 and 47 significant bits, so k P1 and k P2
//                      are exact for k <= 8, and x - k P1 is exact by Sterbenz's lemma: r keeps its
//                      relative accuracy even next to a multiple of pi/2), then Taylor series to
//                      r^17 / r^16 on |r| <= pi/4 (truncation below 7e-17 relative). Larger
//                      arguments, infinities and NaN go to std::sin and std::cos.
//
// Measured against 300-bit mpmath / long double on 2e7 random arguments (including arguments next
// to k pi/2, tiny and near-axis ones): largest relative error 4.2e-16 for upper_angle and 2.2e-16
// for sin_cos (glibc: 1.1e-16 for both); tests/engine/test_batch_kernels.cpp keeps both within
// 4 ulp of glibc on random and edge arguments.
//
// Vectorisation. The batch kernels (manifold/simd_sphere2.hpp) call the *_kernel forms below
// inside loops that GCC turns into SIMD code; they compute exactly what the per-point forms
// compute (see "Two forms" below), so a batch and a loop over the per-point maps give
// bit-identical results.
// The constants were computed with 300-bit arithmetic (mpmath) and are correctly rounded.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace riemlab::trig {

namespace detail {

// atan(k/8), k = 1..8, correctly rounded; as a table for the scalar functions, as named constants
// for the kernels' selects.
inline constexpr double kAtan1 = 0x1.fd5ba9aac2f6ep-4;
inline constexpr double kAtan2 = 0x1.f5b75f92c80ddp-3;
inline constexpr double kAtan3 = 0x1.6f61941e4def1p-2;
inline constexpr double kAtan4 = 0x1.dac670561bb4fp-2;
inline constexpr double kAtan5 = 0x1.1e00babdefeb4p-1;
inline constexpr double kAtan6 = 0x1.4978fa3269ee1p-1;
inline constexpr double kAtan7 = 0x1.700a7c5784634p-1;
inline constexpr double kAtan8 = 0x1.921fb54442d18p-1;
inline constexpr double kAtanEighths[9] = {0.0,    kAtan1, kAtan2, kAtan3, kAtan4,
                                           kAtan5, kAtan6, kAtan7, kAtan8};

// pi/2 = kHalfPi1 + kHalfPi2 + kHalfPi3 + 7e-49 (Cody-Waite split, see the header comment).
inline constexpr double kHalfPi1 = 0x1.921fb54442d20p+0;
inline constexpr double kHalfPi2 = -0x1.ee59d9cceba40p-50;
inline constexpr double kHalfPi3 = 0x1.b839a252049c1p-104;

inline constexpr double kPiHi = 0x1.921fb54442d18p+1;  // pi = kPiHi + kPiLo (+ 1e-33)
inline constexpr double kPiLo = 0x1.1a62633145c07p-53;
inline constexpr double kHalfPi = 0x1.921fb54442d18p+0;  // pi/2 = kHalfPi + kHalfPiLoOnly
inline constexpr double kHalfPiLoOnly = 0x1.1a62633145c07p-54;
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;

constexpr double inverse_factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= i;  // exact: n! < 2^53 for n <= 18
  return 1.0 / f;                       // correctly rounded at compile time
}

// atan(u) for |u| <= 1/16: u - u^3/3 + u^5/5 - ... - u^13/13.
[[gnu::always_inline]] inline double atan_small(double u) {
  const double u2 = u * u;
  const double p =
      -1.0 / 3 +
      u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 + u2 * (-1.0 / 11 + u2 * (1.0 / 13)))));
  return u + u * u2 * p;
}

// sin(r), cos(r) for |r| <= pi/4 (+ rounding): Taylor series to r^17 and r^16.
[[gnu::always_inline]] inline double sin_small(double r) {
  const double r2 = r * r;
  const double p =
      -inverse_factorial(3) +
      r2 * (inverse_factorial(5) +
            r2 * (-inverse_factorial(7) +
                  r2 * (inverse_factorial(9) +
                        r2 * (-inverse_factorial(11) +
                              r2 * (inverse_factorial(13) +
                                    r2 * (-inverse_factorial(15) +
                                          r2 * inverse_factorial(17)))))));
  return r + r * r2 * p;
}
[[gnu::always_inline]] inline double cos_small(double r) {
  const double r2 = r * r;
  const double p =
      -inverse_factorial(2) +
      r2 * (inverse_factorial(4) +
            r2 * (-inverse_factorial(6) +
                  r2 * (inverse_factorial(8) +
                        r2 * (-inverse_factorial(10) +
                              r2 * (inverse_factorial(12) +
                                    r2 * (-inverse_factorial(14) +
                                          r2 * inverse_factorial(16)))))));
  return 1.0 + r2 * p;
}

// The integer nearest to x (ties to even) for |x| < 2^51, in double arithmetic: x + 1.5 2^52 lies
// in [2^52, 2^53), where the doubles are the integers, so the addition rounds the fraction away.
// No conversion to int: GCC would turn the selects on an int k into a switch, i.e. a table
// lookup, and stop vectorising.
[[gnu::always_inline]] inline double round_small(double x) {
  constexpr double kShift = 0x1.8p52;
  return (x + kShift) - kShift;
}

// atan(k/8) for k = 0..8 (held in a double), as selects rather than a table lookup.
[[gnu::always_inline]] inline double atan_eighth(double k) {
  double a = 0.0;
  a = k == 1.0 ? kAtan1 : a;
  a = k == 2.0 ? kAtan2 : a;
  a = k == 3.0 ? kAtan3 : a;
  a = k == 4.0 ? kAtan4 : a;
  a = k == 5.0 ? kAtan5 : a;
  a = k == 6.0 ? kAtan6 : a;
  a = k == 7.0 ? kAtan7 : a;
  a = k == 8.0 ? kAtan8 : a;
  return a;
}

}  // namespace detail

// Two forms of each function, with the same floating-point operations on the same values, hence
// bit-identical results:
//   upper_angle, sin_cos                the per-point functions: a range check, then the
//                                       constants of the octant / quadrant from small tables
//                                       (a load: cheaper than selects, which GCC makes branches
//                                       in scalar code, and unpredictable ones on random data);
//   upper_angle_kernel, sin_cos_kernel  for the vectorised loops: no check, the constants as
//                                       selects and exact arithmetic on 0/1 doubles, since a
//                                       lookup indexed by data needs a gather and stops GCC's
//                                       vectoriser.
// tests/engine/test_batch_kernels.cpp checks that the two agree bit for bit.

namespace detail {

// t = min(y, |x|) / max(y, |x|) in [0, 1] and k = round(8 t): atan(t) = atan(k/8) + atan(u).
struct AngleReduction {
  double t, k, u;
};
[[gnu::always_inline]] inline AngleReduction reduce_angle(double y, double ax) {
  const double t = std::min(y, ax) / std::max(y, ax);
  const double k = round_small(t * 8.0);  // 0..8
  const double c = 0.125 * k;
  return {t, k, (t - c) / (1.0 + t * c)};
}

// r = x - k pi/2 for 0 <= x <= 13, k = round(2 x / pi) in 0..8 (Cody-Waite, see the header).
struct QuadrantReduction {
  double k, r;
};
[[gnu::always_inline]] inline QuadrantReduction reduce_quadrant(double x) {
  const double k = round_small(x * kTwoOverPi);
  return {k, ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3};
}

}  // namespace detail

// The angle is offset + sign * atan(t), with offset and sign chosen by the octant:
//   y <= |x|, x >= 0: a;   y <= |x|, x < 0: pi - a;   y > |x|, x >= 0: pi/2 - a;   else pi/2 + a.

// atan2(y, x) for y >= 0, the angle in [0, pi] of (x, y) from the positive x axis. Any other input
// (y < 0, both zero, infinities, NaN) is passed to std::atan2.
inline double upper_angle(double y, double x) {
  constexpr double kMax = std::numeric_limits<double>::max();
  const double ax = std::abs(x);
  if (!(y >= 0.0 && y <= kMax && ax <= kMax) || (y == 0.0 && ax == 0.0)) return std::atan2(y, x);
  const detail::AngleReduction red = detail::reduce_angle(y, ax);
  const double a = detail::kAtanEighths[static_cast<int>(red.k)] + detail::atan_small(red.u);
  static constexpr double kOffsetHi[4] = {0.0, detail::kPiHi, detail::kHalfPi, detail::kHalfPi};
  static constexpr double kOffsetLo[4] = {0.0, detail::kPiLo, detail::kHalfPiLoOnly,
                                          detail::kHalfPiLoOnly};
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const int octant = 2 * static_cast<int>(y > ax) + static_cast<int>(x < 0.0);
  return (kOffsetHi[octant] + kSign[octant] * a) + kOffsetLo[octant];
}

// upper_angle for finite y >= 0 and finite x, not both zero, without the check.
[[gnu::always_inline]] inline double upper_angle_kernel(double y, double x) {
  const double ax = std::abs(x);
  const detail::AngleReduction red = detail::reduce_angle(y, ax);
  const double a = detail::atan_eighth(red.k) + detail::atan_small(red.u);
  // The octant's table entries as exact arithmetic on 0/1 doubles (nested ?: here lets GCC thread
  // jumps into a control flow it cannot vectorise).
  const double steep = y > ax ? 1.0 : 0.0, negative = x < 0.0 ? 1.0 : 0.0;
  const double flat_negative = (1.0 - steep) * negative;
  const double offset_hi = steep * detail::kHalfPi + flat_negative * detail::kPiHi;
  const double offset_lo = steep * detail::kHalfPiLoOnly + flat_negative * detail::kPiLo;
  const double sign = (1.0 - 2.0 * steep) * (1.0 - 2.0 * negative);
  return (offset_hi + sign * a) + offset_lo;
}

struct SinCos {
  double sin;
  double cos;
};

// The largest |x| the reduction handles (13 < 8.5 pi/2 = 13.35, so k <= 8).
inline constexpr double kSinCosKernelMax = 13.0;

// sin(x) and cos(x) together. |x| > 13, infinities and NaN are passed to std::sin/std::cos.
// With s, c the sine and cosine of r, quadrant k mod 4 gives (sin, cos) = (s, c), (c, -s),
// (-s, -c), (-c, s).
inline SinCos sin_cos(double x) {
  const double ax = std::abs(x);
  if (!(ax <= kSinCosKernelMax)) return {std::sin(x), std::cos(x)};
  const detail::QuadrantReduction red = detail::reduce_quadrant(ax);
  const double sc[2] = {detail::sin_small(red.r), detail::cos_small(red.r)};
  const int q = static_cast<int>(red.k) & 3;
  static constexpr double kSinSign[4] = {1.0, 1.0, -1.0, -1.0};
  static constexpr double kCosSign[4] = {1.0, -1.0, -1.0, 1.0};
  const double sin_ax = kSinSign[q] * sc[q & 1];
  const double cos_ax = kCosSign[q] * sc[(q & 1) ^ 1];
  return {std::signbit(x) ? -sin_ax : sin_ax, cos_ax};
}

// sin(x), cos(x) for 0 <= x <= kSinCosKernelMax, without the check.
[[gnu::always_inline]] inline SinCos sin_cos_kernel(double x) {
  const detail::QuadrantReduction red = detail::reduce_quadrant(x);
  const double s = detail::sin_small(red.r), c = detail::cos_small(red.r);
  // k mod 4 = 2 high + odd from exact double arithmetic; signs as +-1 products, one select.
  const double quadrant = red.k - 4.0 * detail::round_small(red.k * 0.25 - 0.375);  // 0..3
  const double high = detail::round_small(quadrant * 0.5 - 0.25);                 // 0, 0, 1, 1
  const double odd = quadrant - 2.0 * high;                                        // 0, 1, 0, 1
  const bool swap = odd != 0.0;
  const double sin_abs = swap ? c : s, cos_abs = swap ? s : c;
  const double sin_sign = 1.0 - 2.0 * high;
  const double cos_sign = 1.0 - 2.0 * (odd + high - 2.0 * odd * high);  // - for quadrants 1, 2
  return {sin_sign * sin_abs, cos_sign * cos_abs};
}

}  // namespace riemlab::trig
