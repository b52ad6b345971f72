// riemlab figures [--out DIR] [--only NAME ...] [--size WxH] [--scenes DIR] [--list]
//
// Regenerates the paper's figures headlessly (OSMesa): for each figure NAME, its configuration
// SCENES/NAME.json (default: the source tree's assets/figures) is read and checked, the figure is
// built by its pure function (app/figures/), drawn, and written as OUT/NAME.png with OUT/NAME.json
// beside it (the numbers the picture shows). Every configuration is read and every figure built
// before any file is written, so a bad name or a malformed scene file fails before any file is
// written; files are written under temporary names and renamed when complete.
//
// Three things overlap: a worker thread builds the figures in order, this thread draws each one
// as soon as it is built (one GL context), and worker threads encode the PNGs of the figures
// drawn before (and write them once every figure has been built).
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <future>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "app/figures/figure_config.hpp"
#include "app/figures/figure_renderer.hpp"
#include "app/figures/figure_writer.hpp"
#include "app/figures/figures.hpp"

namespace riemlab::app {
namespace {

namespace fs = std::filesystem;

// Figures being encoded while the next one is drawn.
constexpr std::size_t kFiguresEncoding = 2;

struct Options {
  fs::path out = "figures";
  fs::path scenes = figures::default_figure_dir();
  std::vector<std::string> only;
  int width = 1024, height = 1024;
  bool list = false, help = false, quiet = false;
};

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: riemlab figures [--out DIR] [--only NAME ...] [--size WxH] [--scenes DIR]\n"
               "                       [--list] [--quiet]\n\n"
               "  --out DIR      where NAME.png and NAME.json are written (default: figures)\n"
               "  --only NAME... only these figures (default: all)\n"
               "  --size WxH     picture size in pixels (default: 1024x1024)\n"
               "  --scenes DIR   folder of the figure scene files NAME.json (default: %s)\n"
               "  --list         list the figures and exit\n"
               "  --quiet        do not print each file written\n",
               figures::default_figure_dir().c_str());
}

Options parse(Args all) {
  Options o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--out" || a == "-o") {
      o.out = std::string(args.value());
    } else if (a == "--scenes") {
      o.scenes = std::string(args.value());
    } else if (a == "--size") {
      const cli::Size size = cli::parse_size(a, args.value(), 32, 8192);
      o.width = size.width;
      o.height = size.height;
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

std::vector<const figures::FigureEntry*> select(const Options& o) {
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

int run_figures(Args args) {
  const Options o = parse(args);
  if (o.help) {
    print_usage(stdout);
    return 0;
  }
  const std::vector<const figures::FigureEntry*> chosen = select(o);
  if (o.list) {
    for (const figures::FigureEntry& f : figures::registry())
      std::printf("%-6.*s %.*s\n", static_cast<int>(f.name.size()), f.name.data(),
                  static_cast<int>(f.caption.size()), f.caption.data());
    return 0;
  }

  const auto start = std::chrono::steady_clock::now();
  FigureBuilder builder(chosen, o.scenes);  // reads and builds, from now on
  std::promise<void> may_write;
  figures::FigureWriterQueue writer(o.out, kFiguresEncoding, may_write.get_future().share(),
                                    [&](const fs::path& written) {
                                      if (!o.quiet) std::printf("wrote %s (+ .json)\n", written.c_str());
                                    });
  std::size_t count = 0;
  try {
    figures::FigureRenderer renderer;
    while (const figures::Figure* fig = builder.next()) {
      writer.submit(*fig, renderer.draw(*fig, o.width, o.height));
      ++count;
    }
    // Every figure is built: files may be written.
    figures::prepare_output_dir(o.out);
    may_write.set_value();
  } catch (...) {
    may_write.set_exception(std::current_exception());  // the jobs write nothing
    throw;
  }
  writer.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu figures (%dx%d) in %s/ in %.2f s\n", count, o.width, o.height,
              fs::absolute(o.out).lexically_normal().c_str(), seconds);
  return 0;
}

}  // namespace riemlab::app
