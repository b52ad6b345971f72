// `riemlab render SCENE.json -o OUT.png [--size WxH] [--bench N]`: draws a scene file offscreen
// (OSMesa or EGL, no display needed: render/headless_context.hpp) into a 4x multisampled
// framebuffer and writes a PNG.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "scenes/scene_file.hpp"
#include "engine/io/output_file.hpp"
#include "render/image.hpp"
#include "render/offscreen_target.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace riemlab::app {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the whole process (all of llvmpipe's threads), in ms: on a machine shared with
// other work it shows the cost of a frame that wall time inflates.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

constexpr const char* kRenderUsage =
    "usage: riemlab render SCENE.json -o OUT.png [--size WxH] [--bench N]\n"
    "\n"
    "Draws a scene file (format: docs/scene-format.md) offscreen and writes a PNG.\n"
    "  -o, --output OUT.png  the image to write (written atomically; never the scene file, a\n"
    "                        link or a device)\n"
    "  --size WxH            image size in pixels (default: the file's \"size\", or 1024x1024)\n"
    "  --bench N             also draw the scene N more times and print the time per frame\n";

struct RenderOptions {
  std::string scene;
  std::string output;
  std::optional<render::Viewport> size;
  int bench_frames = 0;
};

// Returns nothing if help was asked for.
std::optional<RenderOptions> parse_render_arguments(Args all) {
  RenderOptions o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "-h" || a == "--help") return std::nullopt;
    if (a == "-o" || a == "--output") {
      o.output = args.value();
    } else if (a == "--size") {
      const cli::Size size = cli::parse_size(a, args.value(), 1, render::kMaxImageSide);
      if (static_cast<long long>(size.width) * size.height > render::kMaxImagePixels) {
        throw cli::UsageError("--size: " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                              " is more than " + std::to_string(render::kMaxImagePixels) +
                              " pixels (4096x4096; docs/scene-format.md, Limits)");
      }
      o.size = render::Viewport{size.width, size.height};
    } else if (a == "--bench") {
      o.bench_frames = cli::parse_integer(a, args.value(), 0, 100000);
    } else if (a.starts_with('-')) {
      throw cli::unknown_argument(a);
    } else if (o.scene.empty()) {
      o.scene = a;
    } else {
      throw cli::UsageError("more than one scene file given ('" + o.scene + "', '" +
                            std::string(a) + "')");
    }
  }
  if (o.scene.empty()) throw cli::UsageError("no scene file given");
  if (o.output.empty()) throw cli::UsageError("no output given (-o OUT.png)");
  return o;
}

void bench(render::Renderer& renderer, const render::GlFunctions& gl, const render::Scene& scene,
           const render::Viewport& viewport, int frames) {
  std::vector<double> times;
  const double cpu_start = process_cpu_ms();
  for (int i = 0; i < frames; ++i) {
    const auto start = Clock::now();
    renderer.draw(scene, scene.camera, viewport);
    gl.Finish();
    times.push_back(ms_since(start));
  }
  const double cpu_per_frame = (process_cpu_ms() - cpu_start) / frames;
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  double total = 0.0;
  for (double t : times) total += t;
  std::printf("bench: %d frames at %dx%d: mean %.2f ms, median %.2f ms, min %.2f ms, max %.2f ms "
              "(%.1f frames per second at the median); CPU time of all threads %.2f ms per frame\n",
              frames, viewport.width, viewport.height, total / frames, sorted[sorted.size() / 2],
              sorted.front(), sorted.back(), 1000.0 / sorted[sorted.size() / 2], cpu_per_frame);
}

}  // namespace

void check_render_arguments(Args args) { (void)parse_render_arguments(args); }

int run_render(Args args) {
  const auto start = Clock::now();
  const std::optional<RenderOptions> options = parse_render_arguments(args);
  if (!options) {
    std::fputs(kRenderUsage, stdout);
    std::fputc('\n', stdout);
    std::fputs(render::describe_headless_choice().c_str(), stdout);
    return 0;
  }
  io::check_outputs({{options->output, "-o"}}, {{options->scene, "the scene file"}});
  const scenes::SceneFile file = scenes::load_scene_file(options->scene);
  const double t_scene = ms_since(start);
  const render::Viewport viewport = options->size.value_or(file.size);

  const std::unique_ptr<render::GlContext> made = render::make_headless_context();
  render::GlContext& context = *made;
  const double t_context = ms_since(start);
  render::Renderer renderer(context.gl());
  render::OffscreenTarget target(context.gl(), {viewport.width, viewport.height, 4});
  renderer.draw(file.scene, file.scene.camera, viewport);
  const render::Image image = target.read_rgba();
  const double t_drawn = ms_since(start);
  render::write_png(options->output, image);
  const double t_written = ms_since(start);
  std::printf("wrote %s (%dx%d) in %.0f ms: scene %.0f, context %.0f, first frame %.0f, png %.0f\n",
              options->output.c_str(), viewport.width, viewport.height, t_written, t_scene,
              t_context - t_scene, t_drawn - t_context, t_written - t_drawn);

  if (options->bench_frames > 0) {
    bench(renderer, context.gl(), file.scene, viewport, options->bench_frames);
    const auto png_start = Clock::now();
    const int repeats = 5;
    for (int i = 0; i < repeats; ++i) (void)render::encode_png(image);
    std::printf("bench: PNG encoding %dx%d: %.1f ms\n", viewport.width, viewport.height,
                ms_since(png_start) / repeats);
  }
  return 0;
}

}  // namespace riemlab::app
