// The floor kernels of kernel_floor.hpp: the arithmetic of simd_sphere2.cpp's lanes without the
// checks, flags and fallbacks. Same compile flags and the same run-time ISA choice as the engine.
#include "bench/kernel_floor.hpp"

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "engine/manifold/trigonometry.hpp"

namespace riemlab::bench {
namespace {

constexpr std::size_t kBlock = 256;

struct Rotation {
  double r00, r10, r20, r01, r11, r21, r02, r12, r22;
  explicit Rotation(const double* r)
      : r00(r[0]), r10(r[1]), r20(r[2]), r01(r[3]), r11(r[4]), r21(r[5]), r02(r[6]), r12(r[7]),
        r22(r[8]) {}
};

struct Tangent {
  double v0, v1;
};

// Log_e(R^T x): the engine's lane arithmetic (simd_sphere2.cpp log_lane) without its flag.
[[gnu::always_inline]] inline Tangent log_arith(const Rotation& r, double x0, double x1, double x2) {
  const double y0 = (r.r00 * x0 + r.r10 * x1) + r.r20 * x2;
  const double y1 = (r.r01 * x0 + r.r11 * x1) + r.r21 * x2;
  const double y2 = (r.r02 * x0 + r.r12 * x1) + r.r22 * x2;
  const double s = std::sqrt(y0 * y0 + y1 * y1);
  const double scale = trig::upper_angle_kernel(s, y2) / s;
  return {scale * y0, scale * y1};
}

struct Point {
  double x, y, z;
};

// R Exp_e(v): the engine's exp_body arithmetic without its flag.
[[gnu::always_inline]] inline Point exp_arith(const Rotation& r, double v0, double v1) {
  const double norm = std::sqrt(v0 * v0 + v1 * v1);
  const trig::SinCos sc = trig::sin_cos_kernel(norm);
  const double series = 1.0 - norm * norm / 6.0, quotient = sc.sin / norm;
  const double sinc = norm < 1e-6 ? series : quotient;
  const double p0 = sinc * v0, p1 = sinc * v1, p2 = sc.cos;
  return {(r.r00 * p0 + r.r01 * p1) + r.r02 * p2, (r.r10 * p0 + r.r11 * p1) + r.r12 * p2,
          r.r20 * p0 + (r.r21 * p1 + r.r22 * p2)};
}

[[gnu::always_inline]] inline void log_direct(const double* rotation, const double* __restrict p,
                                              double* __restrict t, std::size_t n) {
  const Rotation r(rotation);
  for (std::size_t i = 0; i < n; ++i) {
    const Tangent v = log_arith(r, p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    t[2 * i] = v.v0;
    t[2 * i + 1] = v.v1;
  }
}

[[gnu::always_inline]] inline void log_blocked(const double* rotation, const double* __restrict p,
                                               double* __restrict t, std::size_t n) {
  const Rotation r(rotation);
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t m = n - b < kBlock ? n - b : kBlock;
    double x[kBlock], y[kBlock], z[kBlock], v0[kBlock], v1[kBlock];
    const double* __restrict q = p + 3 * b;
    for (std::size_t i = 0; i < m; ++i) {
      x[i] = q[3 * i];
      y[i] = q[3 * i + 1];
      z[i] = q[3 * i + 2];
    }
    for (std::size_t i = 0; i < m; ++i) {
      const Tangent v = log_arith(r, x[i], y[i], z[i]);
      v0[i] = v.v0;
      v1[i] = v.v1;
    }
    double* __restrict o = t + 2 * b;
    for (std::size_t i = 0; i < m; ++i) {
      o[2 * i] = v0[i];
      o[2 * i + 1] = v1[i];
    }
  }
}

[[gnu::always_inline]] inline void exp_direct(const double* rotation, const double* __restrict t,
                                              double* __restrict p, std::size_t n) {
  const Rotation r(rotation);
  for (std::size_t i = 0; i < n; ++i) {
    const Point q = exp_arith(r, t[2 * i], t[2 * i + 1]);
    p[3 * i] = q.x;
    p[3 * i + 1] = q.y;
    p[3 * i + 2] = q.z;
  }
}

[[gnu::always_inline]] inline void exp_blocked(const double* rotation, const double* __restrict t,
                                               double* __restrict p, std::size_t n) {
  const Rotation r(rotation);
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t m = n - b < kBlock ? n - b : kBlock;
    double v0[kBlock], v1[kBlock], x[kBlock], y[kBlock], z[kBlock];
    const double* __restrict s = t + 2 * b;
    for (std::size_t i = 0; i < m; ++i) {
      v0[i] = s[2 * i];
      v1[i] = s[2 * i + 1];
    }
    for (std::size_t i = 0; i < m; ++i) {
      const Point q = exp_arith(r, v0[i], v1[i]);
      x[i] = q.x;
      y[i] = q.y;
      z[i] = q.z;
    }
    double* __restrict o = p + 3 * b;
    for (std::size_t i = 0; i < m; ++i) {
      o[3 * i] = x[i];
      o[3 * i + 1] = y[i];
      o[3 * i + 2] = z[i];
    }
  }
}

[[gnu::always_inline]] inline double density_arith(const Rotation& r, double p00, double p10,
                                                   double p01, double p11, double offset,
                                                   double x0, double x1, double x2) {
  const Tangent v = log_arith(r, x0, x1, x2);
  const double w0 = p00 * v.v0 + p01 * v.v1, w1 = p10 * v.v0 + p11 * v.v1;
  return offset + -0.5 * (v.v0 * w0 + v.v1 * w1);
}

[[gnu::always_inline]] inline void density_direct(const double* rotation, const double* q,
                                                  double offset, const double* __restrict p,
                                                  double* __restrict out, std::size_t n) {
  const Rotation r(rotation);
  const double p00 = q[0], p10 = q[1], p01 = q[2], p11 = q[3];
  for (std::size_t i = 0; i < n; ++i)
    out[i] = density_arith(r, p00, p10, p01, p11, offset, p[3 * i], p[3 * i + 1], p[3 * i + 2]);
}

[[gnu::always_inline]] inline void density_blocked(const double* rotation, const double* q,
                                                   double offset, const double* __restrict p,
                                                   double* __restrict out, std::size_t n) {
  const Rotation r(rotation);
  const double p00 = q[0], p10 = q[1], p01 = q[2], p11 = q[3];
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t m = n - b < kBlock ? n - b : kBlock;
    double x[kBlock], y[kBlock], z[kBlock];
    const double* __restrict s = p + 3 * b;
    for (std::size_t i = 0; i < m; ++i) {
      x[i] = s[3 * i];
      y[i] = s[3 * i + 1];
      z[i] = s[3 * i + 2];
    }
    double* __restrict o = out + b;
    for (std::size_t i = 0; i < m; ++i)
      o[i] = density_arith(r, p00, p10, p01, p11, offset, x[i], y[i], z[i]);
  }
}

// Each function in the three builds, as the engine's kernels are.
#define RIEMLAB_FLOOR_CLONES(suffix, attribute)                                                  \
  attribute void log_##suffix(FloorLayout l, const double* r, const double* p, double* t,        \
                              std::size_t n) {                                                   \
    l == FloorLayout::direct ? log_direct(r, p, t, n) : log_blocked(r, p, t, n);                 \
  }                                                                                              \
  attribute void exp_##suffix(FloorLayout l, const double* r, const double* t, double* p,        \
                              std::size_t n) {                                                   \
    l == FloorLayout::direct ? exp_direct(r, t, p, n) : exp_blocked(r, t, p, n);                 \
  }                                                                                              \
  attribute void density_##suffix(FloorLayout l, const double* r, const double* q, double off,   \
                                  const double* p, double* o, std::size_t n) {                   \
    l == FloorLayout::direct ? density_direct(r, q, off, p, o, n)                                \
                             : density_blocked(r, q, off, p, o, n);                              \
  }

RIEMLAB_FLOOR_CLONES(generic, )
#if defined(__GNUC__) && defined(__x86_64__)
#define RIEMLAB_FLOOR_X86 1
RIEMLAB_FLOOR_CLONES(avx2, [[gnu::target("avx2")]])
RIEMLAB_FLOOR_CLONES(avx512, [[gnu::target("avx512f")]])
#endif

struct Kernels {
  decltype(&log_generic) log = log_generic;
  decltype(&exp_generic) exp = exp_generic;
  decltype(&density_generic) density = density_generic;
  const char* isa = "baseline";

  Kernels() {
#ifdef RIEMLAB_FLOOR_X86
    // The engine's rule (simd_sphere2.cpp): RIEMLAB_SIMD=baseline or avx2 caps the choice.
    const char* cap = std::getenv("RIEMLAB_SIMD");
    const std::string_view limit = cap ? cap : "";
    if (limit == "baseline") return;
    if (limit != "avx2" && __builtin_cpu_supports("avx512f")) {
      log = log_avx512, exp = exp_avx512, density = density_avx512, isa = "avx512";
    } else if (__builtin_cpu_supports("avx2")) {
      log = log_avx2, exp = exp_avx2, density = density_avx2, isa = "avx2";
    }
#endif
  }
};

const Kernels& kernels() {
  static const Kernels chosen;
  return chosen;
}

}  // namespace

void floor_s2_log(FloorLayout layout, const double* rotation, const double* points,
                  double* tangents, std::size_t n) {
  kernels().log(layout, rotation, points, tangents, n);
}

void floor_s2_exp(FloorLayout layout, const double* rotation, const double* tangents,
                  double* points, std::size_t n) {
  kernels().exp(layout, rotation, tangents, points, n);
}

void floor_s2_log_density(FloorLayout layout, const double* rotation, const double* precision,
                          double offset, const double* points, double* out, std::size_t n) {
  kernels().density(layout, rotation, precision, offset, points, out, n);
}

const char* floor_isa() { return kernels().isa; }

}  // namespace riemlab::bench
