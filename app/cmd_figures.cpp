// riemlab figures [--out DIR] [--only NAME ...] [--size WxH] [--scenes DIR] [--list]
//
// Regenerates the paper's figures headlessly (OSMesa): for each figure NAME, its configuration
// SCENES/NAME.json (default: the source tree's assets/figures) is read and checked, the figure is
// built by its pure function (app/figures/), drawn, and written as OUT/NAME.png with OUT/NAME.json
// beside it (the numbers the picture shows). Every configuration is read and every figure built
// before anything is drawn, so a bad name or a malformed scene file fails before any file is
// written; files are written under temporary names and renamed when complete.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "app/figures/figure_config.hpp"
#include "app/figures/figure_renderer.hpp"
#include "app/figures/figure_writer.hpp"
#include "app/figures/figures.hpp"
#include "render/scene.hpp"

namespace riemlab::app {
namespace {

namespace fs = std::filesystem;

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
      const cli::Size size = cli::parse_size(a, args.value(), 32, render::kMaxImageSide);
      if (static_cast<long long>(size.width) * size.height > render::kMaxImagePixels) {
        throw cli::UsageError("--size: " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                              " is more than " + std::to_string(render::kMaxImagePixels) +
                              " pixels (4096x4096; docs/scene-format.md, Limits)");
      }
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

}  // namespace

void check_figures_arguments(Args args) {
  const Options o = parse(args);
  if (!o.help) (void)select(o);
}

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
  // 1. Read every configuration and build every figure (pure, no files touched).
  std::vector<figures::Figure> built;
  for (const figures::FigureEntry* f : chosen) {
    const std::string source = (o.scenes / (std::string(f->name) + ".json")).string();
    const json::Value config = figures::load_figure_config(o.scenes, f->name);
    built.push_back(figures::build_figure(*f, config, source));
  }
  // 2. Draw and write them.
  figures::prepare_output_dir(o.out);
  figures::FigureRenderer renderer;
  for (const figures::Figure& fig : built) {
    const render::Image image = renderer.draw(fig, o.width, o.height);
    const fs::path written = figures::write_figure(o.out, fig, image);
    if (!o.quiet) std::printf("wrote %s (+ .json)\n", written.c_str());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu figures (%dx%d) in %s/ in %.2f s\n", built.size(), o.width, o.height,
              fs::absolute(o.out).lexically_normal().c_str(), seconds);
  return 0;
}

}  // namespace riemlab::app
