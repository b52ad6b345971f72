// The floor of the engine's S^2 batch kernels (engine/manifold/simd_sphere2.hpp): the least
// arithmetic per point that computes the same values -- the same rotation, the same angle, sine
// and cosine polynomials (engine/manifold/trigonometry.hpp), the same quadratic form -- and nothing
// else: no validation of the inputs, no flags for the per-point fallback, no error paths. What the
// engine does beyond this floor is the price of its guarantees (every point checked, errors named,
// results bit for bit the per-point maps'); bench_kernel_floor.cpp measures that price.
//
// Compiled like the engine's kernels (-ffp-contract=off -fno-math-errno -fno-trapping-math) for
// baseline x86-64, AVX2 and AVX-512, the best the CPU has picked at run time; RIEMLAB_SIMD=avx2 or
// baseline caps the choice exactly as it caps the engine's. Two layouts are tried for each map,
// and the floor is the faster: straight loops over the arrays of points (GCC's strided loads and
// stores), and blocks of 256 points copied into separate coordinate arrays first.
#pragma once

#include <cstddef>

namespace riemlab::bench {

enum class FloorLayout { direct, blocked };

// tangents[i] = Log_e(R^T points[i]); R column-major 3x3, points / tangents as consecutive doubles.
void floor_s2_log(FloorLayout layout, const double* rotation, const double* points,
                  double* tangents, std::size_t n);
// points[i] = R Exp_e(tangents[i]).
void floor_s2_exp(FloorLayout layout, const double* rotation, const double* tangents,
                  double* points, std::size_t n);
// out[i] = offset - 1/2 v^T P v, v = Log_e(R^T points[i]) (the log-density of eq. 6).
void floor_s2_log_density(FloorLayout layout, const double* rotation, const double* precision,
                          double offset, const double* points, double* out, std::size_t n);

// "avx512", "avx2" or "baseline": the instruction set the floor kernels run with.
const char* floor_isa();

}  // namespace riemlab::bench
