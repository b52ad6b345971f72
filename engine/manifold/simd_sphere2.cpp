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

// Log_g(x) = Log_e(R^T x) (eq. 2; Sphere2::log_e with planar_norm's sqrt branch).
struct Tangent {
  double v0, v1;
};
[[gnu::always_inline]] inline Tangent log_lane(const Rotation& r, double x0, double x1, double x2) {
  // R^T x, associated as Eigen evaluates rotation.transpose() * x: (a0 + a1) + a2.
  const double y0 = (r.r00 * x0 + r.r10 * x1) + r.r20 * x2;
  const double y1 = (r.r01 * x0 + r.r11 * x1) + r.r21 * x2;
  const double y2 = (r.r02 * x0 + r.r12 * x1) + r.r22 * x2;
  const double s = std::sqrt(y0 * y0 + y1 * y1);
  const double scale = trig::upper_angle_kernel(s, y2) / s;
  return {scale * y0, scale * y1};
}

// Whether log_lane cannot be trusted for x (the flag of simd_sphere2.hpp), from the same R^T x.
// With check, the squared norm n2 of x is checked: inside (1 +- tol/2)^2 the rotated point has
// |y|^2 = n2 (R orthonormal to rounding), so s2 <= 4 and |y_z| <= 2 need no test of their own
// (NaN or infinite coordinates make n2 NaN or infinite, and flag the lane).
[[gnu::always_inline]] inline bool log_flag(const Rotation& r, double x0, double x1, double x2,
                                            bool check) {
  const double y0 = (r.r00 * x0 + r.r10 * x1) + r.r20 * x2;
  const double y1 = (r.r01 * x0 + r.r11 * x1) + r.r21 * x2;
  const double s2 = y0 * y0 + y1 * y1;
  // Non-short-circuit | keeps the loop free of branches.
  if (check) {
    const double n2 = (x0 * x0 + x1 * x1) + x2 * x2;
    return !(s2 > kAxisSquared) | !(n2 >= kNormSquaredLow) | !(n2 <= kNormSquaredHigh);
  }
  const double y2 = (r.r02 * x0 + r.r12 * x1) + r.r22 * x2;
  return !(s2 > kAxisSquared) | !(s2 <= 4.0) | !(std::abs(y2) <= 2.0);
}

// How a kernel reads its points and writes its results. blocked: the block's points first copied
// into three arrays of coordinates (structure of arrays), the results likewise copied out, around
// the arithmetic loop; direct: the arithmetic loop reads and writes the interleaved arrays itself.
// Which is faster depends on the instruction set: GCC's AVX-512 code for stride-3 loads (permutes)
// beats the copies, its AVX2 code (scalar inserts) loses badly to them (bench_kernel_floor.cpp
// measures both for the floor). The arithmetic, hence every result, is the same either way.
//
// The flags are ORed together in the arithmetic loop (fused), or in a pass of their own after it
// (separate): with the direct layout, GCC's AVX-512 code for the fused reduction doubled the Log's
// time (0.84 ms against 0.40 ms per 100,000 points; 0.48 ms with the separate pass), while
// elsewhere fusing is the faster. Either way a block with a flagged lane is passed once more to
// write flags[] (flagged lanes are rare: no store per point otherwise).
enum class Layout { direct, blocked };
enum class Flags { fused, separate };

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

// Whether any point of the block is flagged.
[[gnu::always_inline]] inline bool any_log_flag(const Rotation& r, const double* __restrict points,
                                                std::size_t n, bool check) {
  std::int64_t any = 0;
  for (std::size_t i = 0; i < n; ++i)
    any |= static_cast<std::int64_t>(log_flag(r, points[3 * i], points[3 * i + 1], points[3 * i + 2], check));
  return any != 0;
}

// flags[] of a block known to have a flagged point; returns true.
[[gnu::always_inline]] inline bool write_log_flags(const Rotation& r,
                                                   const double* __restrict points, std::size_t n,
                                                   bool check, double* __restrict flags) {
  for (std::size_t i = 0; i < n; ++i)
    flags[i] = log_flag(r, points[3 * i], points[3 * i + 1], points[3 * i + 2], check) ? 1.0 : 0.0;
  return true;
}

template <bool Check, Layout L, Flags F>
[[gnu::always_inline]] inline bool log_body(const double* rotation,
                                            const double* __restrict points,
                                            double* __restrict tangents, std::size_t n,
                                            double* __restrict flags) {
  const Rotation r(rotation);
  std::int64_t any = 0;
  if constexpr (L == Layout::direct) {
    for (std::size_t i = 0; i < n; ++i) {
      const double x0 = points[3 * i], x1 = points[3 * i + 1], x2 = points[3 * i + 2];
      const Tangent v = log_lane(r, x0, x1, x2);
      tangents[2 * i] = v.v0;
      tangents[2 * i + 1] = v.v1;
      if constexpr (F == Flags::fused) any |= static_cast<std::int64_t>(log_flag(r, x0, x1, x2, Check));
    }
  } else {
    PointBlock in;
    split(points, n, in);
    double v0[kBlock], v1[kBlock];
    for (std::size_t i = 0; i < n; ++i) {
      const Tangent v = log_lane(r, in.x[i], in.y[i], in.z[i]);
      v0[i] = v.v0;
      v1[i] = v.v1;
      if constexpr (F == Flags::fused)
        any |= static_cast<std::int64_t>(log_flag(r, in.x[i], in.y[i], in.z[i], Check));
    }
    for (std::size_t i = 0; i < n; ++i) {
      tangents[2 * i] = v0[i];
      tangents[2 * i + 1] = v1[i];
    }
  }
  if constexpr (F == Flags::separate) any = any_log_flag(r, points, n, Check);
  return any != 0 && write_log_flags(r, points, n, Check, flags);
}

// Exp_g(v) = R Exp_e(v), Exp_e(v) = (sin|v| v/|v|, cos|v|) (eq. 1; Sphere2::exp_e).
struct Point {
  double x, y, z;
};
[[gnu::always_inline]] inline Point exp_lane(const Rotation& r, double v0, double v1) {
  const double norm = std::sqrt(v0 * v0 + v1 * v1);
  const trig::SinCos sc = trig::sin_cos_kernel(norm);
  // Both candidates are computed, then selected (a select, not a branch).
  const double series = 1.0 - norm * norm / 6.0, quotient = sc.sin / norm;
  const double sinc = norm < 1e-6 ? series : quotient;
  const double p0 = sinc * v0, p1 = sinc * v1, p2 = sc.cos;
  // R p, associated as Eigen evaluates rotation * point: rows 0-1 (a0 + a1) + a2 (one packet),
  // row 2 a0 + (a1 + a2).
  return {(r.r00 * p0 + r.r01 * p1) + r.r02 * p2, (r.r10 * p0 + r.r11 * p1) + r.r12 * p2,
          r.r20 * p0 + (r.r21 * p1 + r.r22 * p2)};
}

[[gnu::always_inline]] inline bool exp_flag(double v0, double v1) {
  return !(std::sqrt(v0 * v0 + v1 * v1) <= trig::kSinCosKernelMax);
}

template <Layout L>
[[gnu::always_inline]] inline bool exp_body(const double* rotation,
                                            const double* __restrict tangents,
                                            double* __restrict points, std::size_t n,
                                            double* __restrict flags) {
  const Rotation r(rotation);
  std::int64_t any = 0;
  if constexpr (L == Layout::direct) {
    for (std::size_t i = 0; i < n; ++i) {
      const double v0 = tangents[2 * i], v1 = tangents[2 * i + 1];
      const Point p = exp_lane(r, v0, v1);
      points[3 * i] = p.x;
      points[3 * i + 1] = p.y;
      points[3 * i + 2] = p.z;
      any |= static_cast<std::int64_t>(exp_flag(v0, v1));
    }
  } else {
    double v0[kBlock], v1[kBlock];
    for (std::size_t i = 0; i < n; ++i) {
      v0[i] = tangents[2 * i];
      v1[i] = tangents[2 * i + 1];
    }
    PointBlock out;
    for (std::size_t i = 0; i < n; ++i) {
      const Point p = exp_lane(r, v0[i], v1[i]);
      out.x[i] = p.x;
      out.y[i] = p.y;
      out.z[i] = p.z;
      any |= static_cast<std::int64_t>(exp_flag(v0[i], v1[i]));
    }
    for (std::size_t i = 0; i < n; ++i) {
      points[3 * i] = out.x[i];
      points[3 * i + 1] = out.y[i];
      points[3 * i + 2] = out.z[i];
    }
  }
  if (any == 0) return false;
  for (std::size_t i = 0; i < n; ++i)
    flags[i] = exp_flag(tangents[2 * i], tangents[2 * i + 1]) ? 1.0 : 0.0;
  return true;
}

// offset + factor * v^T P v, with P v and the dot product associated as Eigen's
// v.dot(precision * v).
template <Layout L, Flags F>
[[gnu::always_inline]] inline bool quadratic_body(const double* rotation, const double* precision,
                                                  double offset, double factor,
                                                  const double* __restrict points,
                                                  double* __restrict out, std::size_t n,
                                                  double* __restrict flags) {
  const Rotation r(rotation);
  const double p00 = precision[0], p10 = precision[1], p01 = precision[2], p11 = precision[3];
  const auto value = [&](const Tangent& v) {
    const double w0 = p00 * v.v0 + p01 * v.v1, w1 = p10 * v.v0 + p11 * v.v1;
    return offset + factor * (v.v0 * w0 + v.v1 * w1);
  };
  std::int64_t any = 0;
  if constexpr (L == Layout::direct) {
    for (std::size_t i = 0; i < n; ++i) {
      const double x0 = points[3 * i], x1 = points[3 * i + 1], x2 = points[3 * i + 2];
      out[i] = value(log_lane(r, x0, x1, x2));
      if constexpr (F == Flags::fused) any |= static_cast<std::int64_t>(log_flag(r, x0, x1, x2, true));
    }
  } else {
    PointBlock in;
    split(points, n, in);
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = value(log_lane(r, in.x[i], in.y[i], in.z[i]));
      if constexpr (F == Flags::fused)
        any |= static_cast<std::int64_t>(log_flag(r, in.x[i], in.y[i], in.z[i], true));
    }
  }
  if constexpr (F == Flags::separate) any = any_log_flag(r, points, n, true);
  return any != 0 && write_log_flags(r, points, n, true, flags);
}

bool log_generic(const double* r, const double* p, double* t, std::size_t n, bool check,
                 double* f) {
  return check ? log_body<true, Layout::blocked, Flags::fused>(r, p, t, n, f)
               : log_body<false, Layout::blocked, Flags::fused>(r, p, t, n, f);
}
bool exp_generic(const double* r, const double* t, double* p, std::size_t n, double* f) {
  return exp_body<Layout::blocked>(r, t, p, n, f);
}
bool quadratic_generic(const double* r, const double* q, double offset, double factor,
                       const double* p, double* o, std::size_t n, double* f) {
  return quadratic_body<Layout::blocked, Flags::fused>(r, q, offset, factor, p, o, n, f);
}

// The same three functions compiled for an instruction set, each with the layout and flag pass
// that measured fastest there (bench_kernel_floor.cpp: within 1.25x of the floor on both): the
// AVX2 versions run 1.6x and the AVX-512 versions 3x faster than the baseline build.
#define RIEMLAB_SIMD_CLONES(suffix, isa, log_layout, log_flags, exp_layout, q_layout, q_flags)   \
  [[gnu::target(isa)]] bool log_##suffix(const double* r, const double* p, double* t,           \
                                         std::size_t n, bool check, double* f) {                \
    return check ? log_body<true, log_layout, log_flags>(r, p, t, n, f)                          \
                 : log_body<false, log_layout, log_flags>(r, p, t, n, f);                        \
  }                                                                                              \
  [[gnu::target(isa)]] bool exp_##suffix(const double* r, const double* t, double* p,           \
                                         std::size_t n, double* f) {                            \
    return exp_body<exp_layout>(r, t, p, n, f);                                                  \
  }                                                                                              \
  [[gnu::target(isa)]] bool quadratic_##suffix(const double* r, const double* q, double offset, \
                                               double factor, const double* p, double* o,       \
                                               std::size_t n, double* f) {                      \
    return quadratic_body<q_layout, q_flags>(r, q, offset, factor, p, o, n, f);                  \
  }

#if defined(__GNUC__) && defined(__x86_64__)
#define RIEMLAB_SIMD_X86 1
RIEMLAB_SIMD_CLONES(avx2, "avx2", Layout::blocked, Flags::fused, Layout::direct, Layout::blocked,
                    Flags::fused)
RIEMLAB_SIMD_CLONES(avx512, "avx512f", Layout::direct, Flags::separate, Layout::direct,
                    Layout::blocked, Flags::fused)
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
