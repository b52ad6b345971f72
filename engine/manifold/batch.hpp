// The maps of Table I at one fixed base point, and over many points at once.
//
// Log_g and Exp_g (eqs. 1-2) at a fixed g are what likelihoods, MLE iterations and plots evaluate
// over and over. MapsAt<M> validates g once and keeps what depends on g alone: for S^2 the rotation
// R_e^g (the tangent basis of eq. 5), for S^3 the inverse g^-1. Its results are bit for bit those
// of M::log(g, x) and M::exp(g, v), with the same checks and messages for the per-point arguments
// (x off the manifold or at the cut locus, a non-finite v).
//
// log_many / exp_many apply them to a whole array, split over threads for large arrays
// (BatchOptions). On S^2 they run the vectorised kernels of simd_sphere2.hpp (4 or 8 points per
// instruction with AVX2 / AVX-512), which validate every point in the same pass and hand the rare
// special lanes (invalid points, the base point, the cut locus, |v| > 13, non-finite v) to the
// per-point map; each result is still bit for bit M::log(g, x_i) / M::exp(g, v_i), whatever the
// number of threads. A batch with a bad input throws the DomainError of the first bad one, as the
// loop over M::log would, prefixed with the operation and the index ("log_many: point 17: S2 Log_g:
// argument x: (2, 0, 0) is not a point of S2 ..."); the output is then partially written.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>

#include "engine/errors.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/manifold/simd_sphere2.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"
#include "engine/parallel/thread_pool.hpp"

namespace riemlab {

// Log_g, Exp_g at a fixed g for any manifold: forwards to M (nothing to precompute).
template <Manifold M>
class MapsAt {
 public:
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;

  // g is checked by M::log and M::exp on every call.
  explicit MapsAt(const Point& g, std::string_view /*context*/ = {}) : g_(g) {}

  const Point& base() const { return g_; }
  Tangent log(const Point& x) const { return M::log(g_, x); }
  // For an x already validated by the caller (e.g. data checked once on entry).
  Tangent log_unchecked(const Point& x) const { return M::log(g_, x); }
  Point exp(const Tangent& v) const { return M::exp(g_, v); }

 private:
  Point g_;
};

// S^2: Log_g(x) = Log_e(R_e^g^T x), Exp_g(v) = R_e^g Exp_e(v) (eqs. 1-2) with R_e^g computed once.
// The rare inputs Sphere2::log / exp reject (x at the cut locus, a non-finite v) are passed to
// them, so that the error and its message are theirs exactly.
template <>
class MapsAt<Sphere2> {
 public:
  using Point = Sphere2::Point;
  using Tangent = Sphere2::Tangent;

  // context names g in the DomainError raised when it is not on S^2.
  explicit MapsAt(const Point& g, std::string_view context = "S2 Log_g: base point g") : g_(g) {
    Sphere2::check_point(g, context);
    rotation_ = Sphere2::rotation_from_origin(g);
  }

  const Point& base() const { return g_; }
  const Sphere2::Rotation& rotation() const { return rotation_; }
  Tangent log(const Point& x) const {
    Sphere2::check_point(x, "S2 Log_g: argument x");
    const Point y = rotation_.transpose() * x;
    if (y.z() < 0.0 && Sphere2::planar_norm(y.x(), y.y()) <= kCutLocusTolerance)
      return Sphere2::log(g_, x);  // throws its cut-locus DomainError
    return Sphere2::log_e(y);
  }
  // For an x already validated by the caller (e.g. data checked once on entry); at the cut locus
  // Sphere2::log_e raises its DomainError.
  Tangent log_unchecked(const Point& x) const {
    return Sphere2::log_e(rotation_.transpose() * x);
  }
  Point exp(const Tangent& v) const {
    if (!v.allFinite()) return Sphere2::exp(g_, v);  // raises its DomainError for v
    return rotation_ * Sphere2::exp_e(v);
  }

 private:
  Point g_;
  Sphere2::Rotation rotation_;
};

// S^3: Log_g(q) = Log_e(g^-1 * q), Exp_g(v) = g * Exp_e(v) (eqs. 1-2) with g^-1 computed once.
template <>
class MapsAt<UnitQuaternion> {
 public:
  using Point = UnitQuaternion::Point;
  using Tangent = UnitQuaternion::Tangent;

  explicit MapsAt(const Point& g, std::string_view context = "S3 Log_g: base point g")
      : g_(g), inverse_(UnitQuaternion::inverse(g)) {
    UnitQuaternion::check_point(g, context);
  }

  const Point& base() const { return g_; }
  Tangent log(const Point& q) const {
    UnitQuaternion::check_point(q, "S3 Log_g: argument q");
    return log_unchecked(q);
  }
  Tangent log_unchecked(const Point& q) const {
    return UnitQuaternion::log_e(UnitQuaternion::multiply(inverse_, q));
  }
  Point exp(const Tangent& v) const {
    if (!v.allFinite()) return UnitQuaternion::exp(g_, v);  // raises its DomainError for v
    return UnitQuaternion::multiply(g_, UnitQuaternion::exp_e(v));
  }

 private:
  Point g_;
  Point inverse_;
};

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

inline int batch_threads(std::size_t n, const BatchOptions& options) {
  if (options.threads < 0)
    throw Error("batch: threads must be >= 0 (0 = automatic), got " +
                std::to_string(options.threads));
  if (options.threads > 0)
    return static_cast<int>(std::min<std::size_t>(options.threads, std::max<std::size_t>(n, 1)));
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::max<std::size_t>(
      1, std::min(hardware, n / BatchOptions::kMinPointsPerThread)));
}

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

inline void check_batch_sizes(std::size_t in, std::size_t out, std::string_view operation) {
  if (in != out)
    throw DimensionError(std::string(operation) + ": " + std::to_string(in) + " inputs but " +
                         std::to_string(out) + " outputs");
}

// f() for the point of index i; a DomainError is rethrown naming the operation and the index.
template <class F>
auto at_index(std::string_view operation, std::size_t i, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const DomainError& e) {
    throw DomainError(std::string(operation) + ": point " + std::to_string(i) + ": " + e.what());
  }
}

// The S^2 kernels work in place on the doubles of the Eigen vectors.
static_assert(sizeof(Sphere2::Point) == 3 * sizeof(double) &&
              sizeof(Sphere2::Tangent) == 2 * sizeof(double));

// out[i] = Log_g(points[i]) for i in [begin, end): the kernel, then the per-point map (with its
// checks and errors) for the lanes it flagged.
inline void s2_log_range(const MapsAt<Sphere2>& at, std::span<const Sphere2::Point> points,
                         std::span<Sphere2::Tangent> out, std::size_t begin, std::size_t end,
                         std::string_view operation) {
  double flags[simd::kBlock];
  for (std::size_t b = begin; b < end; b += simd::kBlock) {
    const std::size_t m = std::min(simd::kBlock, end - b);
    if (!simd::s2_log_block(at.rotation().data(), points[b].data(), out[b].data(), m, true, flags))
      continue;
    for (std::size_t j = 0; j < m; ++j)
      if (flags[j] != 0.0)
        out[b + j] = at_index(operation, b + j, [&] { return at.log(points[b + j]); });
  }
}

// out[i] = Exp_g(tangents[i]) for i in [begin, end).
inline void s2_exp_range(const MapsAt<Sphere2>& at, std::span<const Sphere2::Tangent> tangents,
                         std::span<Sphere2::Point> out, std::size_t begin, std::size_t end,
                         std::string_view operation) {
  double flags[simd::kBlock];
  for (std::size_t b = begin; b < end; b += simd::kBlock) {
    const std::size_t m = std::min(simd::kBlock, end - b);
    if (!simd::s2_exp_block(at.rotation().data(), tangents[b].data(), out[b].data(), m, flags))
      continue;
    for (std::size_t j = 0; j < m; ++j)
      if (flags[j] != 0.0)
        out[b + j] = at_index(operation, b + j, [&] { return at.exp(tangents[b + j]); });
  }
}

}  // namespace detail

// out[i] = Log_g(points[i]) (eq. 2).
template <Manifold M>
void log_many(const typename M::Point& g, std::span<const typename M::Point> points,
              std::span<typename M::Tangent> out, const BatchOptions& options = {}) {
  constexpr std::string_view op = "log_many";
  detail::check_batch_sizes(points.size(), out.size(), op);
  const MapsAt<M> at(g);
  detail::for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
    if constexpr (std::is_same_v<M, Sphere2>) {
      detail::s2_log_range(at, points, out, begin, end, op);
    } else {
      for (std::size_t i = begin; i < end; ++i)
        out[i] = detail::at_index(op, i, [&] { return at.log(points[i]); });
    }
  });
}

// out[i] = Exp_g(tangents[i]) (eq. 1).
template <Manifold M>
void exp_many(const typename M::Point& g, std::span<const typename M::Tangent> tangents,
              std::span<typename M::Point> out, const BatchOptions& options = {}) {
  constexpr std::string_view op = "exp_many";
  detail::check_batch_sizes(tangents.size(), out.size(), op);
  static const std::string context = [] {
    std::string c = M::name();  // (not M::name() + "...": GCC 12 warns -Warray-bounds falsely)
    c += " Exp_g: base point g";
    return c;
  }();
  const MapsAt<M> at(g, context);
  detail::for_chunks(tangents.size(), options, [&](std::size_t begin, std::size_t end) {
    if constexpr (std::is_same_v<M, Sphere2>) {
      detail::s2_exp_range(at, tangents, out, begin, end, op);
    } else {
      for (std::size_t i = begin; i < end; ++i)
        out[i] = detail::at_index(op, i, [&] { return at.exp(tangents[i]); });
    }
  });
}

}  // namespace riemlab
