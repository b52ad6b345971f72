// Block kernels for the S^2 maps of Table I at one base point g: Log_g and Exp_g (eqs. 1-2) and
// the quadratic form of the Gaussian (eq. 6), over up to kBlock points at a time.
//
// Each kernel is one loop over plain double arrays with no branches and no per-point checks, which
// GCC vectorises (simd_sphere2.cpp, compiled three times: for baseline x86-64, AVX2 and AVX-512,
// the best the CPU has chosen at run time; RIEMLAB_SIMD=baseline or avx2 in the environment caps
// the choice). Points and tangents are read and written in place, as the consecutive doubles of
// arrays of Eigen::Vector3d / Vector2d. The arithmetic is that of the per-point maps operation for
// operation (Sphere2::log_e, exp_e, Eigen's association of the 3x3 products, trig::*_kernel),
// without FMA, so every lane the kernel does not flag is bit for bit M::log / M::exp /
// Gaussian::log_density.
//
// flags[i] != 0 marks a lane the kernel cannot do exactly: with check, a point that might not be
// on S^2 (its squared norm outside (1 +- kPointTolerance/2)^2, NaN, infinities); a rotated point
// within 2e-12 of the axis (the base point itself, where Log is 0, and the cut locus, where Log
// throws; also where planar_norm would use std::hypot); for Exp a |v| beyond
// trig::kSinCosKernelMax or NaN. The caller recomputes those lanes with the per-point map, which
// applies the exact checks and raises the engine's errors. Each kernel returns whether it flagged
// any lane, and writes flags[0..n) only when it did (flagged lanes are rare: the arithmetic loop
// does not store a flag per point).
#pragma once

#include <cstddef>

namespace riemlab::simd {

inline constexpr std::size_t kBlock = 256;  // points per kernel call (flags fit in 2 KiB)

// tangents[i] = Log_e(R^T points[i]) (eq. 2), R = R_e^g column-major (Eigen's storage).
bool s2_log_block(const double* rotation, const double* points, double* tangents, std::size_t n,
                  bool check, double* flags);

// points[i] = R Exp_e(tangents[i]) (eq. 1).
bool s2_exp_block(const double* rotation, const double* tangents, double* points, std::size_t n,
                  double* flags);

// out[i] = offset + factor * v_i^T P v_i with v_i = Log_e(R^T points[i]) and P a 2x2 matrix
// (column-major): the log-density of eq. (6) is offset = log normaliser, factor = -1/2, P =
// Sigma^-1; the squared Mahalanobis distance is offset = 0, factor = 1. Points are checked as in
// s2_log_block with check = true.
bool s2_quadratic_block(const double* rotation, const double* precision, double offset,
                        double factor, const double* points, double* out, std::size_t n,
                        double* flags);

}  // namespace riemlab::simd
