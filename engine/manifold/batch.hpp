// The maps of Table I over many points at once: Log_g and Exp_g (eqs. 1-2) of whole arrays, split
// over threads for large arrays.
//
// A batch of points is an ambient_dim() x N matrix, one point per column (the memory of numpy's
// (N, ambient_dim) C-order arrays, and of std::vector<Eigen::Vector3d>); tangents likewise. On a
// single S^2 factor the vectorised kernels of simd_sphere2.hpp run (4 or 8 points per
// instruction with AVX2 / AVX-512), which validate every point in the same pass and hand the rare
// special lanes (invalid points, the base point, the cut locus, |v| > 13, non-finite v) to the
// per-point map; each result is still bit for bit the per-point map's, whatever the number of
// threads. A batch with a bad input throws the DomainError of the first bad one, as the loop
// would, prefixed with the operation and the index ("log_many: point 17: S2 Log_g: argument x:
// (2, 0, 0) is not a point of S2 ..."); the output is then partially written.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

#include "engine/errors.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/parallel/thread_pool.hpp"

namespace riemlab {

// How a batch is split. threads = 1 (the default) runs in the calling thread; threads = 0 picks
// min(hardware threads, n / kMinPointsPerThread), at least 1; threads = k uses up to k threads
// (never more than one per kTaskPoints points, nor more than 64). The threads come from a
// persistent pool (parallel/thread_pool.hpp) and take tasks of kTaskPoints points from a shared
// counter, so a thread the OS runs late just takes fewer tasks. Waking a worker costs some
// microseconds (a few thousand S^2 logarithms), hence the minimum share for threads = 0. Results
// are identical for any number of threads.
struct BatchOptions {
  int threads = 1;
  static constexpr std::size_t kMinPointsPerThread = 16384;
  static constexpr std::size_t kTaskPoints = 4096;
};

namespace detail {

int batch_threads(std::size_t n, const BatchOptions& options);

// Calls body(begin, end) on consecutive ranges of BatchOptions::kTaskPoints covering [0, n), on
// the threads of `options`; with one thread, once on the whole range. The exception of the lowest
// range wins, i.e. the one a sequential loop would have raised first.
template <class Body>
void for_chunks(std::size_t n, const BatchOptions& options, Body&& body) {
  const int threads = batch_threads(n, options);
  if (threads == 1 || n <= BatchOptions::kTaskPoints) {
    body(std::size_t{0}, n);
    return;
  }
  constexpr std::size_t step = BatchOptions::kTaskPoints;
  parallel::for_tasks((n + step - 1) / step, threads, [&](std::size_t task) {
    body(task * step, std::min(n, (task + 1) * step));
  });
}

void check_batch_sizes(std::size_t in, std::size_t out, std::string_view operation);

}  // namespace detail

// out.col(i) = Log_g(x.col(i)) (eq. 2).
void log_many(const Manifold& m, ConstVectorRef g, ConstMatrixRef x, MatrixRef out,
              const BatchOptions& options = {});

// out.col(i) = Exp_g(v.col(i)) (eq. 1).
void exp_many(const Manifold& m, ConstVectorRef g, ConstMatrixRef v, MatrixRef out,
              const BatchOptions& options = {});

}  // namespace riemlab
