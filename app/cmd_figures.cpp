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
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "app/commands.hpp"
#include "app/figures/figure_config.hpp"
#include "app/figures/figure_renderer.hpp"
#include "app/figures/figure_writer.hpp"
#include "app/figures/figures.hpp"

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

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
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

void parse_size(std::string_view text, Options& o) {
  const std::string s(text);
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 32 || h < 32 || w > 8192 || h > 8192)
    throw UsageError("--size expects WxH with 32 <= W, H <= 8192 (e.g. 1024x1024), got '" + s + "'");
  o.width = w;
  o.height = h;
}

Options parse(Args args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    auto value = [&](std::string_view flag) {
      if (i + 1 >= args.size()) throw UsageError(std::string(flag) + " needs a value");
      return args[++i];
    };
    if (a == "--out" || a == "-o") {
      o.out = std::string(value(a));
    } else if (a == "--scenes") {
      o.scenes = std::string(value(a));
    } else if (a == "--size") {
      parse_size(value(a), o);
    } else if (a == "--only") {
      const std::size_t before = o.only.size();
      while (i + 1 < args.size() && !args[i + 1].starts_with("--")) o.only.emplace_back(args[++i]);
      if (o.only.size() == before) throw UsageError("--only needs at least one figure name");
    } else if (a == "--list") {
      o.list = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a == "--help" || a == "-h") {
      o.help = true;
    } else {
      throw UsageError("unknown argument '" + std::string(a) + "'");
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
    if (!f) throw UsageError("unknown figure '" + name + "' (known: " + known_names() + ")");
    out.push_back(f);
  }
  return out;
}

}  // namespace

int run_figures(Args args) {
  Options o;
  std::vector<const figures::FigureEntry*> chosen;
  try {
    o = parse(args);
    if (o.help) {
      print_usage(stdout);
      return 0;
    }
    chosen = select(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "riemlab figures: %s\n\n", e.what());
    print_usage(stderr);
    return 2;
  }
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
