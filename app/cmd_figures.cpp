// riemlab figures [--out DIR] [--only NAME ...] [--size WxH] [--scale F] [--svg] [--scenes DIR] [--list]
//
// Regenerates the paper's figures headlessly (OSMesa or EGL, chosen at run time:
// render/headless_context.hpp; NAME.json records which drew it): for each figure NAME, its configuration
// SCENES/NAME.json (default: figures/ in riemlab's assets, engine/io/assets.hpp) is read and
// checked, the figure is built by its pure function (scenes/figures/), drawn, and written as
// OUT/NAME.png with OUT/NAME.json beside it (the numbers the picture shows). The outputs are
// checked first (none may be a configuration, a link or a device), then every configuration is
// read and every figure built and drawn before any file is written, so a bad name or a malformed
// scene file fails before any file is written; files are written under temporary names and renamed when
// complete. Each figure has its own default size, 1024 pixels high and as wide as its panels need
// (2048 for two panels); --size sets one size for all, --scale multiplies either (print
// resolution: --scale 2), --svg also writes NAME.svg (render/svg_writer.hpp says what is vector).
// Last, convergence.png and convergence.json: the iterations of every iterative operation of the
// figures drawn (Sec. II-B).
//
// Three things overlap: a worker thread builds the figures in order, this thread draws each one
// as soon as it is built (one GL context), and worker threads encode the PNGs of the figures
// drawn before (and write them once every figure has been built).
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "scenes/figures/convergence.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figure_renderer.hpp"
#include "scenes/figures/figure_writer.hpp"
#include "scenes/figures/figures.hpp"
#include "engine/io/assets.hpp"
#include "engine/io/output_file.hpp"
#include "render/headless_context.hpp"
#include "render/scene.hpp"

namespace riemlab::app {
namespace {

namespace fs = std::filesystem;

// Figures being encoded while the next one is drawn.
constexpr std::size_t kFiguresEncoding = 2;

struct FiguresOptions {
  fs::path out = "figures";
  std::optional<fs::path> scenes;  // default: figures::default_figure_dir()
  std::vector<std::string> only;
  int width = 1024, height = 1024;
  bool size_given = false;
  double scale = 1.0;
  bool svg = false;
  bool list = false, help = false, quiet = false;
};

constexpr int kMaxSide = render::kMaxImageSide;

// --scale's value: a decimal number in [0.25, 8].
double parse_scale(std::string_view option, std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !(value >= 0.25 && value <= 8.0))
    throw cli::UsageError(std::string(option) + ": expected a number in [0.25, 8], got '" + std::string(text) + "'");
  return value;
}

// The picture's size: --size (or the figure's default, design_height high at its aspect), times
// --scale.
std::pair<int, int> picture_size(const FiguresOptions& o, const figures::Figure& fig) {
  const double w = o.size_given ? o.width : fig.design_height * fig.aspect;
  const double h = o.size_given ? o.height : fig.design_height;
  const int width = static_cast<int>(std::lround(w * o.scale)), height = static_cast<int>(std::lround(h * o.scale));
  if (width > kMaxSide || height > kMaxSide || width < 16 || height < 16 ||
      static_cast<long long>(width) * height > render::kMaxImagePixels)
    throw cli::UsageError("--scale " + std::to_string(o.scale) + ": " + fig.name + " would be " +
                          std::to_string(width) + "x" + std::to_string(height) + " pixels; sides must be in [16, " +
                          std::to_string(kMaxSide) + "] and the picture at most " +
                          std::to_string(render::kMaxImagePixels) + " pixels (4096x4096)");
  return {width, height};
}

void print_usage(std::FILE* out) {
  const auto assets = io::find_assets_dir();
  const std::string scenes = assets ? (*assets / "figures").string() : "figures/ in the assets";
  std::fprintf(out,
               "usage: riemlab figures [--out DIR] [--only NAME ...] [--size WxH] [--scale F] [--svg]\n"
               "                       [--scenes DIR] [--list] [--quiet]\n\n"
               "  --out DIR      where NAME.png and NAME.json are written (default: figures)\n"
               "  --only NAME... only these figures (default: all)\n"
               "  --size WxH     picture size in pixels (default: each figure's own, 1024 high,\n"
               "                 2048x1024 for two panels)\n"
               "  --scale F      multiply the size by F in [0.25, 8] (print: --scale 2)\n"
               "  --svg          also write NAME.svg: charts, labels and colour bars as vectors\n"
               "  --scenes DIR   folder of the figure scene files NAME.json (default: %s)\n"
               "  --list         list the figures and exit\n"
               "  --quiet        do not print each file written\n\n%s\n%s",
               scenes.c_str(), io::describe_asset_search().c_str(), render::describe_headless_choice().c_str());
}

FiguresOptions parse_figures_arguments(Args all) {
  FiguresOptions o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--out" || a == "-o") {
      o.out = std::string(args.value());
    } else if (a == "--scenes") {
      o.scenes = std::string(args.value());
    } else if (a == "--size") {
      const cli::Size size = cli::parse_size(a, args.value(), 32, render::kMaxImageSide);
      if (static_cast<long long>(size.width) * size.height > render::kMaxImagePixels) {
        throw cli::UsageError("--size: " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                              " is more than " + std::to_string(render::kMaxImagePixels) +
                              " pixels (4096x4096; docs/scene-format.md, Limits)");
      }
      o.width = size.width;
      o.height = size.height;
      o.size_given = true;
    } else if (a == "--scale") {
      o.scale = parse_scale(a, args.value());
    } else if (a == "--svg") {
      o.svg = true;
    } else if (a == "--only") {
      if (!args.value_follows()) throw cli::UsageError("--only needs at least one figure name");
      while (args.value_follows()) o.only.emplace_back(args.value());
    } else if (a == "--list") {
      o.list = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--help" || a == "-h") {
      o.help = true;
    } else {
      throw cli::unknown_argument(a);
    }
  }
  return o;
}

std::string known_names() {
  std::string names;
  for (const figures::FigureEntry& f : figures::registry())
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

std::vector<const figures::FigureEntry*> select(const FiguresOptions& o) {
  std::vector<const figures::FigureEntry*> out;
  if (o.only.empty()) {
    for (const figures::FigureEntry& f : figures::registry()) out.push_back(&f);
    return out;
  }
  for (const std::string& name : o.only) {
    const figures::FigureEntry* f = figures::find_figure(name);
    if (!f) throw cli::UsageError("unknown figure '" + name + "' (known: " + known_names() + ")");
    out.push_back(f);
  }
  return out;
}

// Builds the chosen figures in order on a thread of its own and hands them out as they are ready.
class FigureBuilder {
 public:
  FigureBuilder(std::vector<const figures::FigureEntry*> chosen, fs::path scenes)
      : chosen_(std::move(chosen)), scenes_(std::move(scenes)), thread_([this] { build_all(); }) {}
  ~FigureBuilder() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    thread_.join();
  }
  FigureBuilder(const FigureBuilder&) = delete;
  FigureBuilder& operator=(const FigureBuilder&) = delete;

  // The next figure in order (it stays valid while the builder lives), or nullptr when all have
  // been handed out; rethrows the error of a figure that could not be read or built.
  const figures::Figure* next() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return built_.size() > taken_ || error_ || done_; });
    if (built_.size() > taken_) return &built_[taken_++];
    if (error_) std::rethrow_exception(error_);
    return nullptr;
  }

 private:
  void build_all() {
    try {
      for (const figures::FigureEntry* f : chosen_) {
        const std::string source = (scenes_ / (std::string(f->name) + ".json")).string();
        const json::Value config = figures::load_figure_config(scenes_, f->name);
        figures::Figure figure = figures::build_figure(*f, config, source);
        const std::lock_guard lock(mutex_);
        if (stop_) return;
        built_.push_back(std::move(figure));
        ready_.notify_one();
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
    const std::lock_guard lock(mutex_);
    done_ = true;
    ready_.notify_one();
  }

  const std::vector<const figures::FigureEntry*> chosen_;
  const fs::path scenes_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<figures::Figure> built_;  // a deque: references stay valid as it grows
  std::size_t taken_ = 0;
  std::exception_ptr error_;
  bool done_ = false, stop_ = false;
  std::thread thread_;  // last: started once the members above exist
};

}  // namespace

void check_figures_arguments(Args args) {
  const FiguresOptions o = parse_figures_arguments(args);
  if (!o.help) (void)select(o);
}

namespace {

// --list: every figure, the paper's first, then those beyond it.
int print_list() {
  for (const figures::FigureEntry& f : figures::registry())
    std::printf("%-11.*s %.*s\n", static_cast<int>(f.name.size()), f.name.data(),
                static_cast<int>(f.caption.size()), f.caption.data());
  return 0;
}

}  // namespace

int run_figures(Args args) {
  const FiguresOptions o = parse_figures_arguments(args);
  if (o.help) {
    print_usage(stdout);
    return 0;
  }
  const std::vector<const figures::FigureEntry*> chosen = select(o);
  if (o.list) return print_list();

  const auto start = std::chrono::steady_clock::now();
  const fs::path scenes = o.scenes ? *o.scenes : figures::default_figure_dir();
  // 1. The output folder, and every output: not one of the configurations read (--out and
  //    --scenes naming one folder), a link or a device.
  figures::prepare_output_dir(o.out);
  std::vector<io::NamedFile> outputs, inputs;
  const auto add_outputs = [&](const std::string& name) {
    for (const char* extension : {".png", ".json", ".svg"}) {
      if (std::string_view(extension) == ".svg" && !o.svg) continue;
      outputs.push_back({(o.out / (name + extension)).string(), "--out"});
    }
  };
  for (const figures::FigureEntry* f : chosen) {
    const std::string name(f->name);
    inputs.push_back({(scenes / (name + ".json")).string(), "the configuration of " + name});
    add_outputs(name);
  }
  add_outputs("convergence");
  io::check_outputs(outputs, inputs);
  // 2. Build (on the builder's thread), draw (here) and encode (on the writer's workers); no file
  //    is written until every figure has been built and drawn.
  FigureBuilder builder(chosen, scenes);
  std::vector<figures::Figure> convergence;
  // The figures as written: their numbers with what drew them. It outlives the writer, whose jobs
  // refer to its elements (a deque: they stay in place as it grows).
  std::deque<figures::Figure> drawn;
  std::promise<void> may_write;
  figures::FigureWriterQueue writer(o.out, kFiguresEncoding, may_write.get_future().share(),
                                    [&](const fs::path& written) {
                                      if (!o.quiet) std::printf("wrote %s (+ .json%s)\n", written.c_str(), o.svg ? ", .svg" : "");
                                    });
  std::vector<std::pair<std::string, std::string>> svgs;
  std::size_t count = 0;
  try {
    figures::FigureRenderer renderer;
    const json::Value drawn_by = renderer.renderer_numbers();
    const auto draw = [&](const figures::Figure& built) {
      figures::Figure& fig = drawn.emplace_back(built);
      fig.numbers.set("renderer", drawn_by);
      const auto [width, height] = picture_size(o, fig);
      writer.submit(fig, renderer.draw(fig, width, height));
      if (o.svg) svgs.emplace_back(fig.name, renderer.draw_svg(fig, width, height));
    };
    std::vector<figures::Figure> all;
    while (const figures::Figure* fig = builder.next()) {
      draw(*fig);
      all.push_back(*fig);
      ++count;
    }
    // The convergence table of the paper's figures drawn, as one more figure (Sec. II-B).
    convergence.push_back(figures::convergence_figure(all));
    draw(convergence.front());
    // 3. Every figure is built and drawn: files may be written.
    for (const auto& [name, svg] : svgs) figures::write_svg(o.out, name, svg);
    may_write.set_value();
  } catch (...) {
    may_write.set_exception(std::current_exception());  // the jobs write nothing
    throw;
  }
  writer.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu figures and the convergence table in %s/ in %.2f s\n", count,
              fs::absolute(o.out).lexically_normal().c_str(), seconds);
  return 0;
}

}  // namespace riemlab::app
