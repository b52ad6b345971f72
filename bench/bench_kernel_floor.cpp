// The S^2 batch kernels against their floor (kernel_floor.hpp): Log_g, Exp_g and the log-density
// of eq. (6) at 100,000 points on one core, the engine's batch functions (every point validated,
// results bit for bit the per-point maps') beside the least arithmetic that computes the same
// values. Both run under the same ISA choice (RIEMLAB_SIMD=avx2 forces AVX2 for both).
//
//   BM_KernelFloor_*/layout   the floor alone, both layouts (0: direct loops, 1: blocks of 256)
//   BM_KernelVsFloor_*        each iteration times the engine, then both floor layouts, on the
//                             same data, in CPU time of the calling thread; counters engine_ms,
//                             floor_ms (the faster layout), their ratio x_floor, each the fastest
//                             of the iterations (the least disturbed by other work on a shared
//                             machine); label: the ISA.
//
//   build/bench/riemlab_bench --benchmark_filter=KernelVsFloor
//   RIEMLAB_SIMD=avx2 build/bench/riemlab_bench --benchmark_filter=KernelVsFloor
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "bench/kernel_floor.hpp"
#include "bench/s2_bench_data.hpp"
#include "engine/typed/batch.hpp"
#include "engine/typed/batch.hpp"

namespace {

using namespace riemlab;
using bench::FloorLayout;
using Point = Sphere2::Point;
using Tangent = Sphere2::Tangent;

struct Data {
  std::vector<Point> points;
  std::vector<Tangent> tangents;
  Point g = bench::test_base_point();
  Sphere2::Rotation rotation = Sphere2::rotation_from_origin(bench::test_base_point());
  Gaussian<Sphere2> gaussian = bench::test_gaussian();
  Sphere2::Rotation gaussian_rotation = Sphere2::rotation_from_origin(bench::test_gaussian().mean());
};

const Data& data() {
  static const Data d = [] {
    Data d;
    std::mt19937_64 rng(bench::kSeed);
    d.points = bench::uniform_points(bench::kManyPoints, rng);
    std::mt19937_64 rng2(bench::kSeed);
    d.tangents = bench::normal_tangents(bench::kManyPoints, rng2);
    return d;
  }();
  return d;
}

enum class Map { log, exp, log_density };

// The floor of `map` over the whole data set, into the output buffers.
void run_floor(Map map, FloorLayout layout, std::vector<Tangent>& t, std::vector<Point>& p,
               std::vector<double>& v) {
  const Data& d = data();
  switch (map) {
    case Map::log:
      bench::floor_s2_log(layout, d.rotation.data(), d.points.data()->data(), t.data()->data(),
                          d.points.size());
      break;
    case Map::exp:
      bench::floor_s2_exp(layout, d.rotation.data(), d.tangents.data()->data(), p.data()->data(),
                          d.tangents.size());
      break;
    case Map::log_density:
      bench::floor_s2_log_density(layout, d.gaussian_rotation.data(),
                                  d.gaussian.precision().data(), d.gaussian.log_normalizer(),
                                  d.points.data()->data(), v.data(), d.points.size());
      break;
  }
}

// The engine's batch function for `map`, one thread.
void run_engine(Map map, std::vector<Tangent>& t, std::vector<Point>& p, std::vector<double>& v) {
  const Data& d = data();
  switch (map) {
    case Map::log: log_many<Sphere2>(d.g, d.points, t); break;
    case Map::exp: exp_many<Sphere2>(d.g, d.tangents, p); break;
    case Map::log_density: log_density_many<Sphere2>(d.gaussian, d.points, v); break;
  }
}

void floor_benchmark(benchmark::State& state, Map map) {
  const FloorLayout layout = state.range(0) == 0 ? FloorLayout::direct : FloorLayout::blocked;
  std::vector<Tangent> t(bench::kManyPoints);
  std::vector<Point> p(bench::kManyPoints);
  std::vector<double> v(bench::kManyPoints);
  for (auto _ : state) {
    run_floor(map, layout, t, p, v);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * bench::kManyPoints));
  state.SetLabel(bench::floor_isa());
}

void vs_floor_benchmark(benchmark::State& state, Map map) {
  std::vector<Tangent> t(bench::kManyPoints);
  std::vector<Point> p(bench::kManyPoints);
  std::vector<double> v(bench::kManyPoints);
  // CPU time of this thread: time the scheduler gave it to other work does not count.
  const auto now = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const auto seconds = [](double a, double b) { return b - a; };
  double engine = std::numeric_limits<double>::infinity(), floor = engine;
  for (auto _ : state) {
    const double t0 = now();
    run_engine(map, t, p, v);
    benchmark::ClobberMemory();
    const double t1 = now();
    run_floor(map, FloorLayout::direct, t, p, v);
    benchmark::ClobberMemory();
    const double t2 = now();
    run_floor(map, FloorLayout::blocked, t, p, v);
    benchmark::ClobberMemory();
    const double t3 = now();
    engine = std::min(engine, seconds(t0, t1));
    floor = std::min({floor, seconds(t1, t2), seconds(t2, t3)});
  }
  state.counters["engine_ms"] = engine * 1e3;
  state.counters["floor_ms"] = floor * 1e3;
  state.counters["x_floor"] = engine / floor;
  state.SetLabel(bench::floor_isa());
}

void BM_KernelFloor_S2_Log100k(benchmark::State& s) { floor_benchmark(s, Map::log); }
void BM_KernelFloor_S2_Exp100k(benchmark::State& s) { floor_benchmark(s, Map::exp); }
void BM_KernelFloor_S2_LogDensity100k(benchmark::State& s) { floor_benchmark(s, Map::log_density); }
BENCHMARK(BM_KernelFloor_S2_Log100k)->ArgName("layout")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_KernelFloor_S2_Exp100k)->ArgName("layout")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_KernelFloor_S2_LogDensity100k)->ArgName("layout")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KernelVsFloor_S2_Log100k(benchmark::State& s) { vs_floor_benchmark(s, Map::log); }
void BM_KernelVsFloor_S2_Exp100k(benchmark::State& s) { vs_floor_benchmark(s, Map::exp); }
void BM_KernelVsFloor_S2_LogDensity100k(benchmark::State& s) { vs_floor_benchmark(s, Map::log_density); }
BENCHMARK(BM_KernelVsFloor_S2_Log100k)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_KernelVsFloor_S2_Exp100k)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_KernelVsFloor_S2_LogDensity100k)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
