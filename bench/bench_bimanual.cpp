// The bimanual cross-validation of Sec. IV: all 495 splits (an MLE on 8 demonstrations' 800 poses
// and the conditioning of 400 validation poses each), on 1 and 2 threads; and its two parts.
#include <benchmark/benchmark.h>

#include "engine/bimanual/crossval.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_csv.hpp"

namespace {

using namespace riemlab;
using namespace riemlab::bimanual;

const std::vector<Demonstration>& pouring_data() {
  static const std::vector<Demonstration> demos = read_pouring_csv(bundled_pouring_csv_path());
  return demos;
}

void BM_BimanualCrossval495(benchmark::State& state) {
  CrossvalOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const CrossvalResult r = run_crossval(pouring_data(), options);
    benchmark::DoNotOptimize(r.box.median);
  }
  state.counters["splits"] = 495;
}
BENCHMARK(BM_BimanualCrossval495)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One split's fit: the MLE on B of 8 demonstrations (800 poses).
void BM_BimanualMle800(benchmark::State& state) {
  const auto& all = pouring_data();
  std::vector<const Demonstration*> training;
  for (int i = 0; i < 8; ++i) training.push_back(&all[i]);
  for (auto _ : state) benchmark::DoNotOptimize(fit_pose_model(training).gaussian.mean());
}
BENCHMARK(BM_BimanualMle800)->Unit(benchmark::kMicrosecond);

// One conditioning P(q_R | x_R, q_L, x_L).
void BM_BimanualCondition(benchmark::State& state) {
  const auto& all = pouring_data();
  const RightOrientationModel model(fit_pose_model(std::span(all)).gaussian);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.condition(all[5].poses[k % 100]).gaussian.mean());
    ++k;
  }
}
BENCHMARK(BM_BimanualCondition)->Unit(benchmark::kNanosecond);

}  // namespace
