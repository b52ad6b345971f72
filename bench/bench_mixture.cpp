// Mixtures (paper Sec. III-C, III-D, IV) on R1 x S2 with the toy example's data:
//   EM, K = 3, 4 demonstrations x 100 points, time-based initialisation to convergence;
//   GMR at 100 time steps with K = 3;
//   one TP-GMM reproduction of the toy example, 2 frames x 100 steps.
// Gauss-Newton loops to |Delta| < 1e-10 unless stated; EM tolerance 1e-5 on the average
// log-likelihood.
#include <benchmark/benchmark.h>

#include <vector>

#include "engine/riemlab.hpp"

namespace {

using namespace riemlab;
using M = toy::TimeSphere;

const toy::ToyExample& example() {
  static const toy::ToyExample e = toy::make_toy_example();  // 4 x 100 points, 100 steps
  return e;
}

std::vector<M::Point> start_frame_data() { return example().local_data[0]; }

// EM from the time-based initialisation to convergence, `options` for both.
void run_em(benchmark::State& state, const EmOptions& options) {
  const std::vector<M::Point> data = start_frame_data();
  TimeBasedOptions<M> init;
  init.regularization = options.regularization;
  init.mean = options.mle;
  int steps = 0;
  for (auto _ : state) {
    const Gmm<M> initial = init_time_based<0, M>(data, 3, init);
    EmFit<M> fit = fit_em<M>(data, initial, options);
    steps = fit.report.steps;
    benchmark::DoNotOptimize(fit);
  }
  state.counters["em_steps"] = steps;
}

// The toy example's EM settings (min-eigenvalue 1e-6, every MLE to |Delta| < 1e-10).
void BM_EmTimeBasedToConvergence_R1xS2_K3_400pts(benchmark::State& state) {
  run_em(state, toy::ToyExampleOptions{}.em);
}
BENCHMARK(BM_EmTimeBasedToConvergence_R1xS2_K3_400pts)->Unit(benchmark::kMillisecond);

// The reference library's settings (shrinkage 1e-3, MLE loops to |Delta| < 1e-4).
void BM_EmTimeBasedToConvergence_R1xS2_K3_400pts_ReferenceSettings(benchmark::State& state) {
  EmOptions o;
  o.regularization = Regularization::shrinkage(1e-3);
  o.mle = GaussNewtonOptions{1e-4, 100, true};
  run_em(state, o);
}
BENCHMARK(BM_EmTimeBasedToConvergence_R1xS2_K3_400pts_ReferenceSettings)->Unit(benchmark::kMillisecond);

void BM_Gmr_R1xS2_K3_100steps(benchmark::State& state) {
  const Gmm<M>& gmm = example().local_models[0];
  std::vector<R1::Point> ts;
  for (int s = 0; s < 100; ++s) ts.push_back(R1::Point::Constant(2.0 * s / 99));
  for (auto _ : state) {
    const Gmr<M, 0> gmr(gmm);
    auto out = gmr(ts);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_Gmr_R1xS2_K3_100steps)->Unit(benchmark::kMillisecond);

void BM_TpGmmReproduction_Toy_2frames_100steps(benchmark::State& state) {
  const toy::Model model(example().local_models);
  std::vector<R1::Point> ts;
  for (double t : example().times) ts.push_back(R1::Point::Constant(t));
  for (auto _ : state) {
    auto out = model.reproduce(example().new_frames, ts);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_TpGmmReproduction_Toy_2frames_100steps)->Unit(benchmark::kMillisecond);

}  // namespace
