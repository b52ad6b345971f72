// SPD(n) beside S^2 (docs/conventions.md, "SPD(n)"): the same workloads on each, built by the
// same code from the manifold's name, so that a row of SPD2 or SPD3 reads against its S2 twin.
//   - Exp and Log of 100,000 points at one base point (batch maps, one thread);
//   - the weighted MLE (Karcher mean, eq. 7) of 1,000 points;
//   - GMR at 100 steps (eqs. 19-25), time -> the factor, from a 5-component model fitted by EM;
//   - the batch LQR of 100 steps tracking that GMR's output (docs/control.md).
// The points are Exp_c(0.5 z) for standard normal z around a fixed c, the demonstrations a smooth
// curve Exp_c(sin(3t) u1 + (t^2 - 0.5) u2) with noise of 0.03 per coordinate.
//
//   build/bench/riemlab_bench --benchmark_filter=Spd --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/control/tracking.hpp"
#include "engine/riemlab.hpp"

namespace {

using namespace riemlab;
using M = riemlab::Manifold;

constexpr unsigned kSpdSeed = 20170102;
constexpr Eigen::Index kManyPoints = 100'000;

// The fixed point c of each manifold's workloads.
Eigen::VectorXd centre(const M& m) {
  Eigen::VectorXd c(m.ambient_dim());
  if (m.key() == "S2") c = Eigen::Vector3d(-0.6, 0.2, 0.5).normalized();
  if (m.key() == "SPD2") c << 2.0, 0.3, 0.3, 1.0;
  if (m.key() == "SPD3") c << 2.0, 0.3, -0.1, 0.3, 1.0, 0.2, -0.1, 0.2, 0.7;
  return c;
}

Eigen::MatrixXd normal_tangents(const M& m, Eigen::Index count, double scale, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd v(m.dim(), count);
  for (double& x : v.reshaped()) x = scale * normal(rng);
  return v;
}

// Exp_c(v) for each column v.
Eigen::MatrixXd points_around(const M& m, const Eigen::MatrixXd& v) {
  Eigen::MatrixXd x(m.ambient_dim(), v.cols());
  exp_many(m, centre(m), v, x, BatchOptions{1});
  return x;
}

void exp_100k(benchmark::State& state, const std::string& name) {
  const M m = M::parse(name);
  std::mt19937_64 rng(kSpdSeed);
  const Eigen::MatrixXd v = normal_tangents(m, kManyPoints, 0.5, rng);
  Eigen::MatrixXd out(m.ambient_dim(), v.cols());
  for (auto _ : state) {
    exp_many(m, centre(m), v, out, BatchOptions{1});
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * v.cols());
}

void log_100k(benchmark::State& state, const std::string& name) {
  const M m = M::parse(name);
  std::mt19937_64 rng(kSpdSeed);
  const Eigen::MatrixXd x = points_around(m, normal_tangents(m, kManyPoints, 0.5, rng));
  Eigen::MatrixXd out(m.dim(), x.cols());
  for (auto _ : state) {
    log_many(m, centre(m), x, out, BatchOptions{1});
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * x.cols());
}

void mle_1000(benchmark::State& state, const std::string& name) {
  const M m = M::parse(name);
  std::mt19937_64 rng(kSpdSeed);
  const Eigen::MatrixXd x = points_around(m, normal_tangents(m, 1000, 0.5, rng));
  std::uniform_real_distribution<double> uniform(0.05, 1.0);
  std::vector<double> weights(x.cols());
  for (double& w : weights) w = uniform(rng);
  for (auto _ : state) {
    auto estimate = mle(m, x, weights);
    benchmark::DoNotOptimize(estimate);
  }
}

// 4 demonstrations x 100 samples of (t, Exp_c(sin(3t) u1 + (t^2 - 0.5) u2 + noise)) on R1 x m.
Eigen::MatrixXd curve_demonstrations(const M& m) {
  std::mt19937_64 rng(kSpdSeed);
  const Eigen::MatrixXd u = normal_tangents(m, 2, 0.6, rng);
  std::normal_distribution<double> noise(0.0, 0.03);
  Eigen::MatrixXd x(1 + m.ambient_dim(), 400);
  for (int i = 0; i < 400; ++i) {
    const double t = (i % 100) / 99.0;
    Eigen::VectorXd v = std::sin(3.0 * t) * u.col(0) + (t * t - 0.5) * u.col(1);
    for (double& c : v) c += noise(rng);
    x(0, i) = t;
    x.col(i).tail(m.ambient_dim()) = m.exp(centre(m), v);
  }
  return x;
}

void gmr_100_steps(benchmark::State& state, const std::string& name) {
  const M m = M::parse(name);
  const Eigen::MatrixXd data = curve_demonstrations(m);
  const Gmm<M> gmm = fit_em(data, init_time_based(M::euclidean(1) * m, data, 0, 5)).gmm;
  const Eigen::RowVectorXd t = Eigen::RowVectorXd::LinSpaced(100, 0.0, 1.0);
  for (auto _ : state) {
    const Gmr<M> gmr(gmm, std::vector<int>{0});
    auto out = gmr.batch(t);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * t.cols());
}

// The batch LQR (engine/control/tracking.hpp, docs/control.md) of 100 steps following that GMR's
// output from a start point off it, at rest.
void track_100_steps(benchmark::State& state, const std::string& name) {
  const M m = M::parse(name);
  const Eigen::MatrixXd data = curve_demonstrations(m);
  const Gmm<M> gmm = fit_em(data, init_time_based(M::euclidean(1) * m, data, 0, 5)).gmm;
  const Gmr<M> gmr(gmm, std::vector<int>{0});
  TrackingReference reference;
  for (const auto& g : gmr.batch(Eigen::RowVectorXd::LinSpaced(100, 0.0, 1.0))) {
    reference.means.push_back(g.gaussian.mean());
    reference.covariances.push_back(g.gaussian.covariance());
  }
  const Eigen::VectorXd start = m.exp(reference.means.front(), Eigen::VectorXd::Constant(m.dim(), 0.1));
  TrackingOptions options;
  options.dt = 0.01;
  int iterations = 0;
  for (auto _ : state) {
    const TrackingResult r = track(m, start, reference, options);
    iterations = r.report.iterations;
    benchmark::DoNotOptimize(r.states.data());
  }
  state.counters["iterations"] = iterations;
}

// "BM_Spd_<workload>/<manifold>" (appends, no literal + string temporaries: GCC 12's false
// -Wstringop-overflow in PCH translation units).
std::string benchmark_name(const char* workload, const std::string& manifold) {
  std::string out = "BM_Spd_";
  out += workload;
  out += '/';
  out += manifold;
  return out;
}

// Each workload on S2, SPD2, SPD3, in that order.
void register_all() {
  for (const std::string name : {"S2", "SPD2", "SPD3"}) {
    benchmark::RegisterBenchmark(benchmark_name("Exp100k", name).c_str(), exp_100k, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(benchmark_name("Log100k", name).c_str(), log_100k, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(benchmark_name("WeightedMle1000", name).c_str(), mle_1000, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(benchmark_name("Gmr_R1xM_K5_100steps", name).c_str(),
                                 gmr_100_steps, name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(benchmark_name("Track_LQR_100steps", name).c_str(),
                                 track_100_steps, name)
        ->Unit(benchmark::kMillisecond);
  }
}

const bool kRegistered = (register_all(), true);

}  // namespace
