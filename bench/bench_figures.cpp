// The explorer's rebuild while a mean is dragged: a figure's typed parameters read once from its
// scene file (assets/figures/NAME.json), then per iteration its first Gaussian's mean (or first
// point) moved along a small circle and the figure built without framing, what FigureModel::build
// does at each step of a drag (app/gui/figure_model.hpp). The explorer's frame adds the 3-D view
// and the panel to this (docs/development.md, "The explorer dragging a mean").
//
//   ./build/bench/riemlab_bench --benchmark_filter=Figure
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/manifold/sphere2.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"

namespace {

using namespace riemlab;

// The first Gaussian's mean, else the first point, that a figure declares.
class FirstMean final : public figures::ParameterVisitor {
 public:
  Eigen::Vector3d* x = nullptr;
  void point(const std::string&, Eigen::Vector3d& p) override {
    if (x == nullptr) x = &p;
  }
  void gaussian(const std::string&, Eigen::Vector3d& mean, Eigen::Matrix2d&) override {
    if (!from_gaussian_) x = &mean;  // (a Gaussian's mean before any point)
    from_gaussian_ = true;
  }
  void toggle(const std::string&, bool&) override {}
  void scalar(const std::string&, double) override {}

 private:
  bool from_gaussian_ = false;
};

void BM_Figure_DragRebuild(benchmark::State& state, const char* name) {
  const figures::FigureEntry& entry = *figures::find_figure(name);
  const json::Value config = figures::load_figure_config(figures::default_figure_dir(), name);
  const std::unique_ptr<figures::FigureParameters> parameters = figures::read_figure(entry, config, name);
  FirstMean first;
  parameters->visit(first);
  if (first.x == nullptr) {
    state.SkipWithError("the figure declares no point to drag");
    return;
  }
  const Eigen::Vector3d start = *first.x;
  int step = 0;
  for (auto _ : state) {
    // 0.05 rad from where the file puts it, a little further round at each step.
    const double a = 0.1 * step++;
    *first.x = S2::exp(start, Eigen::Vector2d(0.05 * std::cos(a), 0.05 * std::sin(a)));
    figures::Figure f = figures::build_figure(*parameters, name, figures::Framing::skip);
    benchmark::DoNotOptimize(f.panels.data());
  }
}

BENCHMARK_CAPTURE(BM_Figure_DragRebuild, fig3a, "fig3a")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Figure_DragRebuild, fig3b, "fig3b")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Figure_DragRebuild, fig4a, "fig4a")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Figure_DragRebuild, fig9, "fig9")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Figure_DragRebuild, s2_tracking, "s2_tracking")->Unit(benchmark::kMillisecond);

}  // namespace
