// The S^2 block kernels of simd_sphere2.hpp.
//
// Every kernel body is an always-inline function instantiated three times: for baseline x86-64
// (SSE2), and with __attribute__((target("avx2"))) and target("avx512f") (4 and 8 doubles per
// instruction); the best one the CPU supports is picked once at run time with
// __builtin_cpu_supports, so the binary runs on any x86-64. This file is compiled with
// -ffp-contract=off -fno-math-errno -fno-trapping-math (engine/CMakeLists.txt):
//   -ffp-contract=off   no fused multiply-add (AVX-512 has FMA): it rounds once where the
//                       per-point code rounds twice, and the kernels must give the per-point
//                       maps' results bit for bit;
//   -fno-math-errno     otherwise std::sqrt keeps a branch to the errno-setting library call;
//   -fno-trapping-math  otherwise a select between two quotients stays a branch ("may trap");
// GCC vectorises no loop with a branch in it. None of the three changes a computed value.
#include "engine/manifold/simd_sphere2.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "engine/manifold/manifold.hpp"
#include "engine/manifold/trigonometry.hpp"

namespace riemlab::simd {
namespace {

// (2e-12)^2. Rotated points with (y_x^2 + y_y^2) at or below it are left to Sphere2::log_e: the
// base point (Log = 0), the cut locus (s <= kCutLocusTolerance, z < 0: DomainError) and the range
// where planar_norm switches to std::hypot (s^2 < 2^-900).
constexpr double kAxisSquared = 4e-24;
static_assert(kAxisSquared >= 4.0 * kCutLocusTolerance * kCutLocusTolerance);

// A point is handed to the exact check when its squared norm is outside (1 +- tol/2)^2: every
// point Sphere2::check_point rejects (|norm - 1| > tol) is flagged, whatever the rounding.
constexpr double kNormSquaredLow = (1.0 - 0.5 * kPointTolerance) * (1.0 - 0.5 * kPointTolerance);
constexpr double kNormSquaredHigh = (1.0 + 0.5 * kPointTolerance) * (1.0 + 0.5 * kPointTolerance);

// R_e^g column-major: r[i + 3 j] = R(i, j).
struct Rotation {
  double r00, r10, r20, r01, r11, r21, r02, r12, r22;
  explicit Rotation(const double* r)
      : r00(r[0]), r10(r[1]), r20(r[2]), r01(r[3]), r11(r[4]), r21(r[5]), r02(r[6]), r12(r[7]),
        r22(r[8]) {}
};

struct LogLane {
  double v0, v1;
  bool flag;
};

// Log_g(x) = Log_e(R^T x) (eq. 2; Sphere2::log_e with planar_norm's sqrt branch).
[[gnu::always_inline]] inline LogLane log_lane(const Rotation& r, double x0, double x1, double x2,
                                               bool check) {
  // R^T x, associated as Eigen evaluates rotation.transpose() * x: (a0 + a1) + a2.
  const double y0 = (r.r00 * x0 + r.r10 * x1) + r.r20 * x2;
  const double y1 = (r.r01 * x0 + r.r11 * x1) + r.r21 * x2;
  const double y2 = (r.r02 * x0 + r.r12 * x1) + r.r22 * x2;
  const double s2 = y0 * y0 + y1 * y1;
  const double s = std::sqrt(s2);
  const double scale = trig::upper_angle_kernel(s, y2) / s;
  // Non-short-circuit | keeps the loop free of branches.
  bool flag = !(s2 > kAxisSquared) | !(s2 <= 4.0) | !(std::abs(y2) <= 2.0);
  if (check) {
    const double n2 = (x0 * x0 + x1 * x1) + x2 * x2;
    flag = flag | !(n2 >= kNormSquaredLow) | !(n2 <= kNormSquaredHigh);
  }
  return {scale * y0, scale * y1, flag};
}

// The points of a block as three arrays of coordinates (structure of arrays): GCC's code for the
// stride-3 loads and stride-2 stores inside the arithmetic loops is much slower than one plain
// copy loop before and after them.
struct PointBlock {
  double x[kBlock], y[kBlock], z[kBlock];
};

[[gnu::always_inline]] inline void split(const double* __restrict points, std::size_t n,
                                         PointBlock& block) {
  for (std::size_t i = 0; i < n; ++i) {
    block.x[i] = points[3 * i];
    block.y[i] = points[3 * i + 1];
    block.z[i] = points[3 * i + 2];
  }
}

template <bool Check>
[[gnu::always_inline]] inline bool log_body(const double* rotation,
                                            const double* __restrict points,
                                            double* __restrict tangents, std::size_t n,
                                            double* __restrict flags) {
  const Rotation r(rotation);
  PointBlock in;
  split(points, n, in);
  double v0[kBlock], v1[kBlock];
  std::int64_t any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LogLane lane = log_lane(r, in.x[i], in.y[i], in.z[i], Check);
    v0[i] = lane.v0;
    v1[i] = lane.v1;
    flags[i] = lane.flag ? 1.0 : 0.0;
    any |= static_cast<std::int64_t>(lane.flag);
  }
  for (std::size_t i = 0; i < n; ++i) {
    tangents[2 * i] = v0[i];
    tangents[2 * i + 1] = v1[i];
  }
  return any != 0;
}

// Exp_g(v) = R Exp_e(v), Exp_e(v) = (sin|v| v/|v|, cos|v|) (eq. 1; Sphere2::exp_e).
[[gnu::always_inline]] inline bool exp_body(const double* rotation,
                                            const double* __restrict tangents,
                                            double* __restrict points, std::size_t n,
                                            double* __restrict flags) {
  const Rotation r(rotation);
  double v0[kBlock], v1[kBlock];
  for (std::size_t i = 0; i < n; ++i) {
    v0[i] = tangents[2 * i];
    v1[i] = tangents[2 * i + 1];
  }
  PointBlock out;
  std::int64_t any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double norm = std::sqrt(v0[i] * v0[i] + v1[i] * v1[i]);
    const trig::SinCos sc = trig::sin_cos_kernel(norm);
    // Both candidates are computed, then selected (a select, not a branch).
    const double series = 1.0 - norm * norm / 6.0, quotient = sc.sin / norm;
    const double sinc = norm < 1e-6 ? series : quotient;
    const double p0 = sinc * v0[i], p1 = sinc * v1[i], p2 = sc.cos;
    // R p, associated as Eigen evaluates rotation * point: rows 0-1 (a0 + a1) + a2 (one packet),
    // row 2 a0 + (a1 + a2).
    out.x[i] = (r.r00 * p0 + r.r01 * p1) + r.r02 * p2;
    out.y[i] = (r.r10 * p0 + r.r11 * p1) + r.r12 * p2;
    out.z[i] = r.r20 * p0 + (r.r21 * p1 + r.r22 * p2);
    const bool flag = !(norm <= trig::kSinCosKernelMax);
    flags[i] = flag ? 1.0 : 0.0;
    any |= static_cast<std::int64_t>(flag);
  }
  for (std::size_t i = 0; i < n; ++i) {
    points[3 * i] = out.x[i];
    points[3 * i + 1] = out.y[i];
    points[3 * i + 2] = out.z[i];
  }
  return any != 0;
}

// offset + factor * v^T P v, with P v and the dot product associated as Eigen's
// v.dot(precision * v).
[[gnu::always_inline]] inline bool quadratic_body(const double* rotation, const double* precision,
                                                  double offset, double factor,
                                                  const double* __restrict points,
                                                  double* __restrict out, std::size_t n,
                                                  double* __restrict flags) {
  const Rotation r(rotation);
  const double p00 = precision[0], p10 = precision[1], p01 = precision[2], p11 = precision[3];
  PointBlock in;
  split(points, n, in);
  std::int64_t any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LogLane lane = log_lane(r, in.x[i], in.y[i], in.z[i], true);
    const double w0 = p00 * lane.v0 + p01 * lane.v1, w1 = p10 * lane.v0 + p11 * lane.v1;
    out[i] = offset + factor * (lane.v0 * w0 + lane.v1 * w1);
    flags[i] = lane.flag ? 1.0 : 0.0;
    any |= static_cast<std::int64_t>(lane.flag);
  }
  return any != 0;
}

bool log_generic(const double* r, const double* p, double* t, std::size_t n, bool check,
                 double* f) {
  return check ? log_body<true>(r, p, t, n, f) : log_body<false>(r, p, t, n, f);
}
bool exp_generic(const double* r, const double* t, double* p, std::size_t n, double* f) {
  return exp_body(r, t, p, n, f);
}
bool quadratic_generic(const double* r, const double* q, double offset, double factor,
                       const double* p, double* o, std::size_t n, double* f) {
  return quadratic_body(r, q, offset, factor, p, o, n, f);
}

// The same three functions compiled for an instruction set: on this project's benchmark machine
// (AMD EPYC, Zen 4) the AVX2 versions run 1.6x and the AVX-512 versions 3x faster than the
// baseline build.
#define RIEMLAB_SIMD_CLONES(suffix, isa)                                                         \
  [[gnu::target(isa)]] bool log_##suffix(const double* r, const double* p, double* t,           \
                                         std::size_t n, bool check, double* f) {                \
    return check ? log_body<true>(r, p, t, n, f) : log_body<false>(r, p, t, n, f);              \
  }                                                                                              \
  [[gnu::target(isa)]] bool exp_##suffix(const double* r, const double* t, double* p,           \
                                         std::size_t n, double* f) {                            \
    return exp_body(r, t, p, n, f);                                                              \
  }                                                                                              \
  [[gnu::target(isa)]] bool quadratic_##suffix(const double* r, const double* q, double offset, \
                                               double factor, const double* p, double* o,       \
                                               std::size_t n, double* f) {                      \
    return quadratic_body(r, q, offset, factor, p, o, n, f);                                     \
  }

#if defined(__GNUC__) && defined(__x86_64__)
#define RIEMLAB_SIMD_X86 1
RIEMLAB_SIMD_CLONES(avx2, "avx2")
RIEMLAB_SIMD_CLONES(avx512, "avx512f")
#endif

// The kernels for this CPU, chosen once. The environment variable RIEMLAB_SIMD=baseline or
// RIEMLAB_SIMD=avx2 caps the choice, so that tests and benchmarks can run every version on one
// machine.
struct Kernels {
  decltype(&log_generic) log = log_generic;
  decltype(&exp_generic) exp = exp_generic;
  decltype(&quadratic_generic) quadratic = quadratic_generic;

  Kernels() {
#ifdef RIEMLAB_SIMD_X86
    const char* cap = std::getenv("RIEMLAB_SIMD");
    const std::string_view limit = cap ? cap : "";
    if (limit == "baseline") return;
    if (limit != "avx2" && __builtin_cpu_supports("avx512f")) {
      log = log_avx512, exp = exp_avx512, quadratic = quadratic_avx512;
    } else if (__builtin_cpu_supports("avx2")) {
      log = log_avx2, exp = exp_avx2, quadratic = quadratic_avx2;
    }
#endif
  }
};

const Kernels& kernels() {
  static const Kernels chosen;
  return chosen;
}

}  // namespace

bool s2_log_block(const double* rotation, const double* points, double* tangents, std::size_t n,
                  bool check, double* flags) {
  return kernels().log(rotation, points, tangents, n, check, flags);
}

bool s2_exp_block(const double* rotation, const double* tangents, double* points, std::size_t n,
                  double* flags) {
  return kernels().exp(rotation, tangents, points, n, flags);
}

bool s2_quadratic_block(const double* rotation, const double* precision, double offset,
                        double factor, const double* points, double* out, std::size_t n,
                        double* flags) {
  return kernels().quadratic(rotation, precision, offset, factor, points, out, n, flags);
}

}  // namespace riemlab::simd
