// Engine workloads on S^2 and R^1 x S^2.
//
// Each benchmark does the full work a user would time, on fixed-seed random data, every iteration
// (nothing is cached across iterations: the batch functions validate every point and recompute
// R_e^g on every call). Times are wall-clock (UseRealTime), so a busy machine shows in them; the
// CPU column shows the calling thread's share. Counter: items_per_second, points (or inputs, or
// operations) per second of wall time.
//
// No speed-up over another library is computed here: a ratio is only meaningful when both sides
// ran in one session on one machine, and the reference library is not part of this build. The
// floor of the S^2 batch kernels (the least arithmetic per point) is measured beside them, in
// bench_kernel_floor.cpp.
//
// The *_PerPoint variants loop over the per-point maps, the *_Batch ones call the batch functions
// (vectorised S^2 kernels, manifold/simd_sphere2.hpp) on 1 and 2 threads (a persistent pool,
// parallel/thread_pool.hpp). The machine is shared: report medians of repetitions, and the load
// average printed in the header.
//
//   ./build-perf/bench/riemlab_bench --benchmark_filter=Engine --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true        (one command line)
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "bench/s2_bench_data.hpp"
#include "engine/typed/batch.hpp"
#include "engine/typed/condition.hpp"
#include "engine/typed/mle.hpp"
#include "engine/typed/product.hpp"
#include "engine/typed/batch.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"

namespace {

using riemlab::S2;
using Point = S2::Point;
using Tangent = S2::Tangent;
using R1xS2 = riemlab::Product<riemlab::R1, riemlab::S2>;

using riemlab::bench::kManyPoints;
using riemlab::bench::kSeed;
using riemlab::bench::normal_tangents;
using riemlab::bench::test_gaussian;
using riemlab::bench::uniform_points;

// Marks the benchmark with its item count.
void report(benchmark::State& state, std::size_t items_per_iteration) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * items_per_iteration));
}

// ---- log-likelihood of one Gaussian at 100,000 points ------------------------------------------

void BM_Engine_S2_LogLikelihood100k_PerPoint(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const auto gaussian = test_gaussian();
  const auto points = uniform_points(kManyPoints, rng);
  std::vector<double> out(points.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = gaussian.log_density(points[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, points.size());
}
BENCHMARK(BM_Engine_S2_LogLikelihood100k_PerPoint)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Engine_S2_LogLikelihood100k_Batch(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const auto gaussian = test_gaussian();
  const auto points = uniform_points(kManyPoints, rng);
  std::vector<double> out(points.size());
  const riemlab::BatchOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    riemlab::log_density_many<S2>(gaussian, points, out, options);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, points.size());
}
BENCHMARK(BM_Engine_S2_LogLikelihood100k_Batch)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- Log_g of 100,000 points -------------------------------------------------------------------

void BM_Engine_S2_Log100k_PerPoint(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Point g = riemlab::bench::test_base_point();
  const auto points = uniform_points(kManyPoints, rng);
  std::vector<Tangent> out(points.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = S2::log(g, points[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, points.size());
}
BENCHMARK(BM_Engine_S2_Log100k_PerPoint)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Engine_S2_Log100k_Batch(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Point g = riemlab::bench::test_base_point();
  const auto points = uniform_points(kManyPoints, rng);
  std::vector<Tangent> out(points.size());
  const riemlab::BatchOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    riemlab::log_many<S2>(g, points, out, options);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, points.size());
}
BENCHMARK(BM_Engine_S2_Log100k_Batch)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- Exp_g of 100,000 tangent vectors ----------------------------------------------------------

void BM_Engine_S2_Exp100k_PerPoint(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Point g = riemlab::bench::test_base_point();
  const auto tangents = normal_tangents(kManyPoints, rng);
  std::vector<Point> out(tangents.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < tangents.size(); ++i) out[i] = S2::exp(g, tangents[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, tangents.size());
}
BENCHMARK(BM_Engine_S2_Exp100k_PerPoint)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Engine_S2_Exp100k_Batch(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Point g = riemlab::bench::test_base_point();
  const auto tangents = normal_tangents(kManyPoints, rng);
  std::vector<Point> out(tangents.size());
  const riemlab::BatchOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    riemlab::exp_many<S2>(g, tangents, out, options);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  report(state, tangents.size());
}
BENCHMARK(BM_Engine_S2_Exp100k_Batch)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- weighted MLE of 1,000 points --------------------------------------------------------------

void BM_Engine_S2_WeightedMle1000(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const auto source = test_gaussian();
  std::vector<Point> points(1000);
  for (Point& p : points) p = source.sample(rng);
  std::uniform_real_distribution<double> uniform(0.05, 1.0);
  std::vector<double> weights(points.size());
  for (double& w : weights) w = uniform(rng);
  int iterations = 0;
  for (auto _ : state) {
    auto estimate = riemlab::mle<S2>(points, weights);
    iterations = estimate.report.iterations;
    benchmark::DoNotOptimize(estimate);
  }
  report(state, 1);
  state.counters["gn_iterations"] = iterations;
}
BENCHMARK(BM_Engine_S2_WeightedMle1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

// ---- product of 2 Gaussians to convergence -----------------------------------------------------

void BM_Engine_S2_Product2(benchmark::State& state) {
  Eigen::Matrix2d sigma_a, sigma_b;
  sigma_a << 0.05, 0.01, 0.01, 0.02;
  sigma_b << 0.03, -0.012, -0.012, 0.06;
  const std::vector<riemlab::Gaussian<S2>> factors = {
      {Point(0.2, 0.3, 0.9).normalized(), sigma_a},
      {Point(0.7, -0.2, 0.6).normalized(), sigma_b}};
  int iterations = 0;
  for (auto _ : state) {
    auto estimate = riemlab::product<S2>(factors);
    iterations = estimate.report.iterations;
    benchmark::DoNotOptimize(estimate);
  }
  report(state, 1);
  state.counters["gn_iterations"] = iterations;
}
BENCHMARK(BM_Engine_S2_Product2)->Unit(benchmark::kMicrosecond)->UseRealTime();

// ---- conditioning on R1 x S2 at 100 time inputs ------------------------------------------------

riemlab::Gaussian<R1xS2> test_joint() {
  R1xS2::Point mean;
  mean << 0.5, Point(0.1, 0.6, 0.7).normalized();
  Eigen::Matrix3d sigma;  // time correlated with both sphere directions
  sigma << 0.25, 0.06, -0.04,  //
      0.06, 0.05, 0.004,       //
      -0.04, 0.004, 0.03;
  return {mean, sigma};
}

std::vector<riemlab::R1::Point> time_inputs() {
  std::vector<riemlab::R1::Point> t(100);
  for (std::size_t i = 0; i < t.size(); ++i)
    t[i] = riemlab::R1::Point(-0.5 + 2.0 * static_cast<double>(i) / (t.size() - 1));
  return t;
}

// A Conditioner holds a copy of the joint Gaussian and the options, nothing precomputed: building
// one per input (riemlab::condition) and reusing one measured the same (0.276 vs 0.286 ms in the
// issue's run), so only this one, as a user calls it, is kept.
void BM_Engine_R1xS2_Condition100(benchmark::State& state) {
  const auto joint = test_joint();
  const auto inputs = time_inputs();
  for (auto _ : state) {
    const riemlab::Conditioner<R1xS2, 0> conditioner(joint);
    for (const auto& t : inputs) {
      auto estimate = conditioner(t);
      benchmark::DoNotOptimize(estimate);
    }
  }
  report(state, inputs.size());
}
BENCHMARK(BM_Engine_R1xS2_Condition100)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
