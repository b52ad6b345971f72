// Renderer workloads on llvmpipe (OSMesa): the heatmap of the true log-likelihood of a product of
// 3 Gaussians on S^2 (paper eq. 12) at 1024x1024 with 4x MSAA and 1 sample (draw, glFinish each
// frame; the field is baked once, before the timed frames, as it is once per edit); the same into
// the float target the tests read; baking the field into its cube map (the cost of an edit: the GUI
// drags at bake + draw per frame); and PNG encoding of a frame (with the file's size).
// Goals (issue 15): <= 16 ms at 1 sample, <= 25 ms with 4x MSAA, PNG <= 30 ms.
//
//   ./build/bench/riemlab_bench --benchmark_filter='Render|Bake'
// The CPU column of the drawing and baking benchmarks is the whole process's (llvmpipe's and the
// pool's threads included): on a shared machine it moves less than the wall-clock time.
//   LP_NUM_THREADS=1 ... for llvmpipe on one thread
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"
#include "render/field_grid.hpp"
#include "render/image.hpp"
#include "render/offscreen_target.hpp"
#include "render/osmesa_context.hpp"
#include "render/renderer.hpp"

namespace {

using namespace riemlab;

render::OsmesaContext& context() {
  static render::OsmesaContext c;
  c.make_current();
  return c;
}

// The three Gaussians of assets/scenes/product_of_three.json, as the renderer's field terms.
render::Scene product_heatmap_scene() {
  const std::array<Gaussian<Sphere2>, 3> gaussians = {
      Gaussian<Sphere2>(Eigen::Vector3d(0.6, 0.0, 0.8), (Eigen::Matrix2d() << 0.06, 0.02, 0.02, 0.03).finished()),
      Gaussian<Sphere2>(Eigen::Vector3d(0.0, 0.6, 0.8), (Eigen::Matrix2d() << 0.04, -0.01, -0.01, 0.08).finished()),
      Gaussian<Sphere2>(Eigen::Vector3d(0.48, 0.6, 0.64), (Eigen::Matrix2d() << 0.05, 0.0, 0.0, 0.05).finished())};
  render::Heatmap heatmap;
  heatmap.field.combine = render::FieldCombine::sum;  // eq. (12)
  for (const auto& g : gaussians) {
    render::FieldTerm t;
    t.rotation = Sphere2::rotation_from_origin(g.mean()).cast<float>();
    t.precision = g.precision().cast<float>();
    t.constant = static_cast<float>(g.log_normalizer());
    heatmap.field.terms.push_back(t);
  }
  heatmap.low = -400.0f;
  heatmap.high = 5.0f;
  heatmap.colorbar = false;
  render::Scene scene;
  scene.sphere.heatmap = heatmap;
  scene.camera.distance = 3.2;  // the sphere fills most of the frame
  return scene;
}

void BM_RenderProductHeatmap1024(benchmark::State& state) {
  auto& c = context();
  const render::Scene scene = product_heatmap_scene();
  render::Renderer renderer(c.gl());
  const render::Viewport viewport{1024, 1024};
  render::OffscreenTarget target(c.gl(), {1024, 1024, static_cast<int>(state.range(0))});
  renderer.draw(scene, scene.camera, viewport);  // the shader's first use compiles it (JIT)
  c.gl().Finish();
  for (auto _ : state) {
    renderer.draw(scene, scene.camera, viewport);
    c.gl().Finish();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderProductHeatmap1024)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_RenderProductFieldValues1024(benchmark::State& state) {
  auto& c = context();
  const render::Scene scene = product_heatmap_scene();
  render::Renderer renderer(c.gl());
  const render::Viewport viewport{1024, 1024};
  render::OffscreenTarget target(c.gl(), {1024, 1024, 1, render::TargetFormat::r32f});
  renderer.draw_field_values(scene, scene.camera, viewport);
  c.gl().Finish();
  for (auto _ : state) {
    renderer.draw_field_values(scene, scene.camera, viewport);
    c.gl().Finish();
  }
}
BENCHMARK(BM_RenderProductFieldValues1024)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_RenderPngEncode1024(benchmark::State& state) {
  auto& c = context();
  const render::Scene scene = product_heatmap_scene();
  render::Renderer renderer(c.gl());
  render::OffscreenTarget target(c.gl(), {1024, 1024, 4});
  renderer.draw(scene, scene.camera, {1024, 1024});
  const render::Image image = target.read_rgba();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = render::encode_png(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
}
BENCHMARK(BM_RenderPngEncode1024)->Unit(benchmark::kMillisecond)->UseRealTime();

// The bake of one edit: the field of the 3 Gaussians at the 393,216 texel centres of the cube map,
// with the engine's S^2 kernels, on 1 or 2 threads of the engine's pool (upload not included).
void BM_BakeField(benchmark::State& state) {
  const render::Scene scene = product_heatmap_scene();
  for (auto _ : state) {
    const render::FieldGrid grid =
        render::bake_field(scene.sphere.heatmap->field, render::kFieldFaceSize,
                           static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(grid.values.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 6 *
                          render::kFieldFaceSize * render::kFieldFaceSize);
}
BENCHMARK(BM_BakeField)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
