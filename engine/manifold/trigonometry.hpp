// Fast double-precision angle, sine and cosine for the sphere maps' hot paths.
//
// Log on S^2 and S^3 needs one atan2 per point and Exp one sine and one cosine; glibc 2.36 spends
// about 30 ns on an atan2 and 20 ns on a sine-cosine pair, more than everything else in the map
// together. The functions here are plain C++ (no tables larger than nine numbers, no intrinsics)
// and stay within a few units in the last place of the exact result:
//
//   upper_angle(y, x)  atan2(y, x) for y >= 0: the reduction t -> c + atan((t - c)/(1 + t c))
//                      with c = k/8 leaves |u| <= 1/16, where the Taylor series of atan to u^13
//                      has relative truncation error below (1/16)^14 / 15 = 9e-19. The division
//                      and the reduction add at most ~2 ulp; the result is within ~3 ulp
//                      (6.7e-16 relative) of the exact angle.
//   sin_cos(x)         sin(x), cos(x) for |x| <= 8.5 pi/2: x - k pi/2 with k pi/2 held in three
//                      doubles (the subtraction of the leading one is exact by Sterbenz's lemma,
//                      so the reduced argument keeps its relative accuracy even next to a multiple
//                      of pi/2), then Taylor series to r^17 / r^16 on |r| <= pi/4 (truncation
//                      below 7e-17 relative). Larger arguments, infinities and NaN go to std::sin
//                      and std::cos.
//
// Measured against long double atan2l/sinl/cosl on 2e7 random arguments (including arguments next
// to k pi/2, tiny and near-axis ones): largest relative error 4.2e-16 for upper_angle and 2.2e-16
// for sin_cos (glibc: 1.1e-16 for both).
//
// Both fall back to the standard library for every input outside their range, so they are total
// functions with the standard library's behaviour there (NaN in, NaN out). The constants below were
// computed with 300-bit arithmetic (mpmath) and are correctly rounded.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace riemlab::trig {

namespace detail {

// atan(k/8), k = 0..8, correctly rounded.
inline constexpr double kAtanEighths[9] = {
    0.0,
    0x1.fd5ba9aac2f6ep-4,
    0x1.f5b75f92c80ddp-3,
    0x1.6f61941e4def1p-2,
    0x1.dac670561bb4fp-2,
    0x1.1e00babdefeb4p-1,
    0x1.4978fa3269ee1p-1,
    0x1.700a7c5784634p-1,
    0x1.921fb54442d18p-1,
};

// k pi/2 = hi + lo + lo2, k = 0..8 (hi correctly rounded, lo and lo2 the rounded remainders).
inline constexpr double kHalfPiHi[9] = {
    0.0,
    0x1.921fb54442d18p+0,
    0x1.921fb54442d18p+1,
    0x1.2d97c7f3321d2p+2,
    0x1.921fb54442d18p+2,
    0x1.f6a7a2955385ep+2,
    0x1.2d97c7f3321d2p+3,
    0x1.5fdbbe9bba775p+3,
    0x1.921fb54442d18p+3,
};
inline constexpr double kHalfPiLo[9] = {
    0.0,
    0x1.1a62633145c07p-54,
    0x1.1a62633145c07p-53,
    0x1.a79394c9e8a0ap-53,
    0x1.1a62633145c07p-52,
    0x1.60fafbfd97309p-52,
    0x1.a79394c9e8a0ap-52,
    0x1.ee2c2d963a10cp-52,
    0x1.1a62633145c07p-51,
};
inline constexpr double kHalfPiLo2[9] = {
    0.0,
    -0x1.f1976b7ed8fbcp-110,
    -0x1.f1976b7ed8fbcp-109,
    0x1.456737b06ea1ap-107,
    -0x1.f1976b7ed8fbcp-108,
    -0x1.9b7f5197a3cebp-106,
    0x1.456737b06ea1ap-106,
    0x1.326e07c4088efp-109,
    -0x1.f1976b7ed8fbcp-107,
};

inline constexpr double kPiHi = 0x1.921fb54442d18p+1;  // pi = kPiHi + kPiLo (+ 1e-33)
inline constexpr double kPiLo = 0x1.1a62633145c07p-53;
inline constexpr double kHalfPi = 0x1.921fb54442d18p+0;
inline constexpr double kHalfPiLoOnly = 0x1.1a62633145c07p-54;
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;

constexpr double inverse_factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= i;  // exact: n! < 2^53 for n <= 18
  return 1.0 / f;                       // correctly rounded at compile time
}

// atan(u) for |u| <= 1/16: u - u^3/3 + u^5/5 - ... - u^13/13.
inline double atan_small(double u) {
  const double u2 = u * u;
  const double p =
      -1.0 / 3 +
      u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 + u2 * (-1.0 / 11 + u2 * (1.0 / 13)))));
  return u + u * u2 * p;
}

// sin(r), cos(r) for |r| <= pi/4 (+ rounding): Taylor series to r^17 and r^16.
inline double sin_small(double r) {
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
inline double cos_small(double r) {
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

}  // namespace detail

// atan2(y, x) for y >= 0, the angle in [0, pi] of (x, y) from the positive x axis. Any other input
// (y < 0, both zero, infinities, NaN) is passed to std::atan2.
inline double upper_angle(double y, double x) {
  constexpr double kMax = std::numeric_limits<double>::max();
  const double ax = std::abs(x);
  if (!(y >= 0.0 && y <= kMax && ax <= kMax) || (y == 0.0 && ax == 0.0)) return std::atan2(y, x);
  // Branch-free (the quadrant of random data is unpredictable): t = min/max in [0, 1], and the
  // angle is offset + sign * atan(t) with offset and sign chosen by the octant.
  const double t = std::min(y, ax) / std::max(y, ax);
  const int k = static_cast<int>(t * 8.0 + 0.5);
  const double c = 0.125 * k;
  const double a = detail::kAtanEighths[k] + detail::atan_small((t - c) / (1.0 + t * c));
  // octant = 2 [y > |x|] + [x < 0]:  a,  pi - a,  pi/2 - a,  pi/2 + a
  static constexpr double kOffsetHi[4] = {0.0, detail::kPiHi, detail::kHalfPi, detail::kHalfPi};
  static constexpr double kOffsetLo[4] = {0.0, detail::kPiLo, detail::kHalfPiLoOnly,
                                          detail::kHalfPiLoOnly};
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const int octant = 2 * static_cast<int>(y > ax) + static_cast<int>(x < 0.0);
  return (kOffsetHi[octant] + kSign[octant] * a) + kOffsetLo[octant];
}

struct SinCos {
  double sin;
  double cos;
};

// sin(x) and cos(x) together. |x| > 8.5 pi/2, infinities and NaN are passed to std::sin/std::cos.
inline SinCos sin_cos(double x) {
  const double ax = std::abs(x);
  if (!(ax <= 13.0)) return {std::sin(x), std::cos(x)};  // 13 < 8.5 pi/2 = 13.35
  const int k = static_cast<int>(ax * detail::kTwoOverPi + 0.5);  // nearest multiple of pi/2
  const double r =
      ((ax - detail::kHalfPiHi[k]) - detail::kHalfPiLo[k]) - detail::kHalfPiLo2[k];
  const double s = detail::sin_small(r), c = detail::cos_small(r);
  // Quadrant k mod 4 of |x|: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s); branch-free.
  const int q = k & 3;
  const double sc[2] = {s, c};
  static constexpr double kSinSign[4] = {1.0, 1.0, -1.0, -1.0};
  static constexpr double kCosSign[4] = {1.0, -1.0, -1.0, 1.0};
  const double sin_ax = kSinSign[q] * sc[q & 1];
  const double cos_ax = kCosSign[q] * sc[(q & 1) ^ 1];
  return {std::signbit(x) ? -sin_ax : sin_ax, cos_ax};
}

}  // namespace riemlab::trig
