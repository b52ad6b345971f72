// File input and output: parsing and writing the largest JSON document the project has (the
// reference statistics, 0.36 MB, 15,000 values), and writing a 1024x1024 PNG atomically (encode,
// temporary file, fsync, rename). The PNG case was a test asserting "under 100 ms" of CPU time
// (tests/render/test_camera_mesh_png.cpp); its time is measured here, its behaviour tested there.
//
//   ./build/bench/riemlab_bench --benchmark_filter=Io
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "engine/io/json.hpp"
#include "render/image.hpp"

namespace {

using namespace riemlab;

const std::string& statistics_text() {
  static const std::string text =
      json::read_text_file(std::string(RIEMLAB_SOURCE_DIR) + "/tests/reference/statistics.json");
  return text;
}

void BM_Io_ParseStatisticsJson(benchmark::State& state) {
  const std::string& text = statistics_text();
  for (auto _ : state) {
    json::Value doc = json::parse(text, "statistics.json");
    benchmark::DoNotOptimize(doc);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_Io_ParseStatisticsJson)->Unit(benchmark::kMillisecond);

void BM_Io_DumpStatisticsJson(benchmark::State& state) {
  const json::Value doc = json::parse(statistics_text(), "statistics.json");
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = json::dump(doc, 2);
    bytes += text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_Io_DumpStatisticsJson)->Unit(benchmark::kMillisecond);

// Like a rendered heatmap: a smoothly shaded disc on a white background.
render::Image shaded_disc(int size) {
  render::Image image{size, size, std::vector<std::uint8_t>(static_cast<std::size_t>(size) * size * 4)};
  const double c = size / 2.0, radius = 0.4 * size;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * size + x) * 4;
      const double r = std::hypot(x - c, y - c);
      const bool inside = r < radius;
      p[0] = static_cast<std::uint8_t>(inside ? 128 + 127 * std::sin(x * 0.01) : 255);
      p[1] = static_cast<std::uint8_t>(inside ? 128 + 127 * std::cos(y * 0.013) : 255);
      p[2] = static_cast<std::uint8_t>(inside ? 255 * (1.0 - r / radius) : 255);
      p[3] = 255;
    }
  }
  return image;
}

// CPU time of the writing thread (Google Benchmark's default), so other load counts little.
void BM_Io_WritePng1024(benchmark::State& state) {
  const render::Image image = shaded_disc(1024);
  const auto path = std::filesystem::temp_directory_path() / "riemlab_bench_io.png";
  for (auto _ : state) render::write_png(path, image);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Io_WritePng1024)->Unit(benchmark::kMillisecond);

}  // namespace
