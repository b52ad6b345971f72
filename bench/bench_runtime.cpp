// The engine's workloads on the run-time path alone: a Manifold value ("S2", "R1xS2",
// "R1xR3xS3"), points as columns of dynamic matrices, Gaussian<Manifold> and the functions on it.
//
// The S^2 and R1xS2 rows time exactly the data of bench_engine.cpp and bench_mixture.cpp (same
// seeds, same Gaussians), so that each BM_Runtime_* is comparable with its typed twin, and with
// the same benchmark of an earlier build (whose typed path was a separate fixed-size
// implementation), when both run on one machine in one session. The R1xR3xS3 rows (time ->
// position and orientation) are a user's own product that only the run-time path serves.
//
//   build/bench/riemlab_bench --benchmark_filter='Runtime|Engine|Gmr|Em'
//       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "bench/allocation_counter.hpp"
#include "bench/s2_bench_data.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/riemlab.hpp"

namespace {

using namespace riemlab;
using riemlab::bench::kManyPoints;
using riemlab::bench::kSeed;
using M = riemlab::Manifold;

// The columns of a vector of fixed-size vectors.
template <class V>
Eigen::MatrixXd columns_of(const std::vector<V>& v) {
  Eigen::MatrixXd out(V::RowsAtCompileTime, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out.col(i) = v[i];
  return out;
}

Gaussian<M> s2_gaussian() { return bench::test_gaussian().runtime(); }

// ---- S^2: the batches ------------------------------------------------------------------------

void BM_Runtime_S2_LogLikelihood100k_Batch(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Gaussian<M> g = s2_gaussian();
  const Eigen::MatrixXd x = columns_of(bench::uniform_points(kManyPoints, rng));
  Eigen::VectorXd out(x.cols());
  const BatchOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    log_density_many(g, x, out, options);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * x.cols());
}
BENCHMARK(BM_Runtime_S2_LogLikelihood100k_Batch)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Runtime_S2_Log100k_Batch(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Eigen::VectorXd g = bench::test_base_point();
  const Eigen::MatrixXd x = columns_of(bench::uniform_points(kManyPoints, rng));
  Eigen::MatrixXd out(2, x.cols());
  const BatchOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    log_many(M::sphere2(), g, x, out, options);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * x.cols());
}
BENCHMARK(BM_Runtime_S2_Log100k_Batch)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Runtime_S2_Exp100k_Batch(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const Eigen::VectorXd g = bench::test_base_point();
  const Eigen::MatrixXd v = columns_of(bench::normal_tangents(kManyPoints, rng));
  Eigen::MatrixXd out(3, v.cols());
  const BatchOptions options{static_cast<int>(state.range(0))};
  for (auto _ : state) {
    exp_many(M::sphere2(), g, v, out, options);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * v.cols());
}
BENCHMARK(BM_Runtime_S2_Exp100k_Batch)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- S^2 and R1 x S2: the small operations -----------------------------------------------------

void BM_Runtime_S2_WeightedMle1000(benchmark::State& state) {
  std::mt19937_64 rng(kSeed);
  const auto source = bench::test_gaussian();
  std::vector<Sphere2::Point> points(1000);
  for (auto& p : points) p = source.sample(rng);
  std::uniform_real_distribution<double> uniform(0.05, 1.0);
  std::vector<double> weights(points.size());
  for (double& w : weights) w = uniform(rng);
  const Eigen::MatrixXd x = columns_of(points);
  for (auto _ : state) {
    auto estimate = mle(M::sphere2(), x, weights);
    benchmark::DoNotOptimize(estimate);
  }
}
BENCHMARK(BM_Runtime_S2_WeightedMle1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Runtime_S2_Product2(benchmark::State& state) {
  Eigen::Matrix2d sigma_a, sigma_b;
  sigma_a << 0.05, 0.01, 0.01, 0.02;
  sigma_b << 0.03, -0.012, -0.012, 0.06;
  const std::vector<Gaussian<M>> factors = {
      {M::sphere2(), Eigen::Vector3d(0.2, 0.3, 0.9).normalized(), sigma_a},
      {M::sphere2(), Eigen::Vector3d(0.7, -0.2, 0.6).normalized(), sigma_b}};
  for (auto _ : state) {
    auto estimate = product(factors);
    benchmark::DoNotOptimize(estimate);
  }
}
BENCHMARK(BM_Runtime_S2_Product2)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Runtime_R1xS2_Condition100(benchmark::State& state) {
  const M m = M::parse("R1xS2");
  Eigen::VectorXd mean(4);
  mean << 0.5, Eigen::Vector3d(0.1, 0.6, 0.7).normalized();
  Eigen::Matrix3d sigma;  // the joint of bench_engine.cpp
  sigma << 0.25, 0.06, -0.04, 0.06, 0.05, 0.004, -0.04, 0.004, 0.03;
  const Gaussian<M> joint(m, mean, sigma);
  Eigen::MatrixXd t(1, 100);
  for (int i = 0; i < 100; ++i) t(0, i) = -0.5 + 2.0 * i / 99.0;
  for (auto _ : state) {
    const Conditioner<M> conditioner(joint, std::vector<int>{0});
    for (Eigen::Index i = 0; i < t.cols(); ++i) {
      auto estimate = conditioner(t.col(i));
      benchmark::DoNotOptimize(estimate);
    }
  }
  state.SetItemsProcessed(state.iterations() * t.cols());
}
BENCHMARK(BM_Runtime_R1xS2_Condition100)->Unit(benchmark::kMicrosecond)->UseRealTime();

const toy::ToyExample& example() {
  static const toy::ToyExample e = toy::make_toy_example();
  return e;
}

void BM_Runtime_Em_R1xS2_K3_400pts_ReferenceSettings(benchmark::State& state) {
  const M m = M::parse("R1xS2");
  const Eigen::MatrixXd x = columns_of(example().local_data[0]);
  EmOptions o;
  o.regularization = Regularization::shrinkage(1e-3);
  o.mle = GaussNewtonOptions{1e-4, 100, true};
  const TimeBasedOptions<M> init{o.regularization, TimeBins::Closed, o.mle, {}};
  for (auto _ : state) {
    EmFit<M> fit = fit_em(x, init_time_based(m, x, 0, 3, init), o);
    benchmark::DoNotOptimize(fit);
  }
}
BENCHMARK(BM_Runtime_Em_R1xS2_K3_400pts_ReferenceSettings)->Unit(benchmark::kMillisecond);

void BM_Runtime_Gmr_R1xS2_K3_100steps(benchmark::State& state) {
  const Gmm<M>& gmm = example().local_models[0].runtime();
  Eigen::MatrixXd t(1, 100);
  for (int s = 0; s < 100; ++s) t(0, s) = 2.0 * s / 99;
  for (auto _ : state) {
    const Gmr<M> gmr(gmm, std::vector<int>{0});
    auto out = gmr.batch(t);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_Runtime_Gmr_R1xS2_K3_100steps)->Unit(benchmark::kMillisecond);

// ---- R1 x R3 x S3: time -> position and orientation ---------------------------------------------

// 4 demonstrations x 100 samples of a pose that moves along a curve and turns, with noise.
Eigen::MatrixXd pose_demonstrations() {
  const M m = M::parse("R1xR3xS3");
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> noise(0.0, 0.02);
  Eigen::MatrixXd x(8, 400);
  for (int n = 0; n < 400; ++n) {
    const double t = (n % 100) / 99.0;
    Eigen::VectorXd v(7);
    v << 0.0, std::cos(2 * t), std::sin(2 * t), 0.3 * t, 0.5 * t, -0.3 * t * t, 0.2 * t;
    for (int j = 1; j < 7; ++j) v[j] += noise(rng);
    x.col(n) = m.exp(m.origin(), v);
    x(0, n) = t;
  }
  return x;
}

const Gmm<M>& pose_model() {
  static const Gmm<M> gmm = [] {
    const Eigen::MatrixXd x = pose_demonstrations();
    const M m = M::parse("R1xR3xS3");
    return fit_em(x, init_time_based(m, x, 0, 5)).gmm;
  }();
  return gmm;
}

void BM_Runtime_R1xR3xS3_Mle400(benchmark::State& state) {
  const Eigen::MatrixXd x = pose_demonstrations();
  const M m = M::parse("R1xR3xS3");
  for (auto _ : state) {
    auto estimate = mle(m, x);
    benchmark::DoNotOptimize(estimate);
  }
}
BENCHMARK(BM_Runtime_R1xR3xS3_Mle400)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Runtime_R1xR3xS3_Condition100(benchmark::State& state) {
  const Gaussian<M>& joint = pose_model().component(2);
  Eigen::MatrixXd t(1, 100);
  for (int i = 0; i < 100; ++i) t(0, i) = i / 99.0;
  for (auto _ : state) {
    const Conditioner<M> conditioner(joint, std::vector<int>{0});
    for (Eigen::Index i = 0; i < t.cols(); ++i) {
      auto estimate = conditioner(t.col(i));
      benchmark::DoNotOptimize(estimate);
    }
  }
  state.SetItemsProcessed(state.iterations() * t.cols());
}
BENCHMARK(BM_Runtime_R1xR3xS3_Condition100)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Runtime_R1xR3xS3_Em_K5_400pts(benchmark::State& state) {
  const Eigen::MatrixXd x = pose_demonstrations();
  const M m = M::parse("R1xR3xS3");
  int steps = 0;
  for (auto _ : state) {
    EmFit<M> fit = fit_em(x, init_time_based(m, x, 0, 5));
    steps = fit.report.steps;
    benchmark::DoNotOptimize(fit);
  }
  state.counters["em_steps"] = steps;
}
BENCHMARK(BM_Runtime_R1xR3xS3_Em_K5_400pts)->Unit(benchmark::kMillisecond);

void BM_Runtime_R1xR3xS3_Gmr_K5_100steps(benchmark::State& state) {
  Eigen::MatrixXd t(1, 100);
  for (int s = 0; s < 100; ++s) t(0, s) = s / 99.0;
  for (auto _ : state) {
    const Gmr<M> gmr(pose_model(), std::vector<int>{0});
    auto out = gmr.batch(t);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_Runtime_R1xR3xS3_Gmr_K5_100steps)->Unit(benchmark::kMillisecond);

// One GMR query per control tick on a model loaded from its file (R1xR3xS3, K = 5), with the
// Prediction and Workspace of the previous tick (docs/embedding.md): the time of a query, and the
// heap allocations it makes (none after the first).
void BM_GmrPerTick(benchmark::State& state) {
  const learn::Model model{{pose_model()}, false, {}};
  const learn::Model loaded =
      learn::model_from_json(json::parse(json::dump(learn::to_json(model)), "model.json"));
  const int time[] = {0};
  const Gmr<M> gmr(loaded.gmm(), time);
  Gmr<M>::Prediction out;
  Gmr<M>::Workspace work;
  Eigen::VectorXd t(1);
  t[0] = 0.0;
  gmr.predict(t, out, work);  // the first query sizes the buffers
  int tick = 0;
  const std::uint64_t before = bench::allocations();
  for (auto _ : state) {
    t[0] = (tick++ % 100) / 99.0;
    gmr.predict(t, out, work);
    benchmark::DoNotOptimize(out.mean.data());
  }
  state.counters["allocations_per_query"] =
      static_cast<double>(bench::allocations() - before) / static_cast<double>(state.iterations());
  state.counters["components"] = static_cast<double>(loaded.gmm().size());
}
BENCHMARK(BM_GmrPerTick)->Unit(benchmark::kMicrosecond);

}  // namespace
