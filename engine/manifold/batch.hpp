// The maps of Table I at one fixed base point, and over many points at once.
//
// Log_g and Exp_g (eqs. 1-2) at a fixed g are what likelihoods, MLE iterations and plots evaluate
// over and over. MapsAt<M> validates g once and keeps what depends on g alone: for S^2 the rotation
// R_e^g (the tangent basis of eq. 5), for S^3 the inverse g^-1. Its results are bit for bit those
// of M::log(g, x) and M::exp(g, v), with the same checks and messages for the per-point arguments.
//
// log_many / exp_many apply them to a whole array, split over threads for large arrays
// (BatchOptions). A batch with a bad point throws the error of the first bad point, as the loop
// over M::log would; the output is then partially written.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <span>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "engine/errors.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"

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
    return log_unchecked(x);
  }
  Tangent log_unchecked(const Point& x) const {
    return Sphere2::log_e(rotation_.transpose() * x);
  }
  Point exp(const Tangent& v) const { return rotation_ * Sphere2::exp_e(v); }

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
    return UnitQuaternion::multiply(g_, UnitQuaternion::exp_e(v));
  }

 private:
  Point g_;
  Point inverse_;
};

// How a batch is split. threads = 1 (the default) runs in the calling thread; threads = 0 picks
// min(hardware threads, n / kMinPointsPerThread), at least 1; threads = k uses k threads. Starting
// a thread costs tens of microseconds (about 2,000 logarithms), hence the minimum share. Threads
// pay off only on idle cores: on the shared 2-core benchmark machine, 2 threads made a 100,000-point
// batch 1.3-2.8x slower in wall time (bench/bench_engine.cpp, threads:2), so the default is 1.
struct BatchOptions {
  int threads = 1;
  static constexpr std::size_t kMinPointsPerThread = 16384;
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

// Calls body(begin, end) on contiguous chunks covering [0, n), one chunk per thread (the calling
// thread takes the first). Every thread is joined before anything is rethrown; the exception of the
// lowest chunk wins, i.e. the one a sequential loop would have raised first.
template <class Body>
void for_chunks(std::size_t n, const BatchOptions& options, Body&& body) {
  const int threads = batch_threads(n, options);
  if (threads == 1) {
    body(std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(threads);
  auto run = [&](int chunk) {
    const std::size_t begin = n * chunk / threads, end = n * (chunk + 1) / threads;
    try {
      body(begin, end);
    } catch (...) {
      errors[chunk] = std::current_exception();
    }
  };
  {
    std::vector<std::jthread> workers;
    workers.reserve(threads - 1);
    for (int chunk = 1; chunk < threads; ++chunk) workers.emplace_back(run, chunk);
    run(0);
  }  // joins
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

inline void check_batch_sizes(std::size_t in, std::size_t out, std::string_view operation) {
  if (in != out)
    throw DimensionError(std::string(operation) + ": " + std::to_string(in) + " inputs but " +
                         std::to_string(out) + " outputs");
}

}  // namespace detail

// out[i] = Log_g(points[i]) (eq. 2).
template <Manifold M>
void log_many(const typename M::Point& g, std::span<const typename M::Point> points,
              std::span<typename M::Tangent> out, const BatchOptions& options = {}) {
  detail::check_batch_sizes(points.size(), out.size(), "log_many");
  const MapsAt<M> at(g);
  detail::for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) out[i] = at.log(points[i]);
  });
}

// out[i] = Exp_g(tangents[i]) (eq. 1).
template <Manifold M>
void exp_many(const typename M::Point& g, std::span<const typename M::Tangent> tangents,
              std::span<typename M::Point> out, const BatchOptions& options = {}) {
  detail::check_batch_sizes(tangents.size(), out.size(), "exp_many");
  const MapsAt<M> at(g, M::name() + " Exp_g: base point g");
  detail::for_chunks(tangents.size(), options, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) out[i] = at.exp(tangents[i]);
  });
}

}  // namespace riemlab
