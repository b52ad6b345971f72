// `riemlab show MODEL.json [--data DEMOS.csv] [--reproduction OUT.csv|OUT.json] [--frames F.json]
// -o FIG.png [--svg] [--size WxH]`: the figure of a fitted model (app/show/show_figure.hpp), one
// panel per factor of its manifold, written as FIG.png with FIG.json (the numbers it shows) and,
// with --svg, FIG.svg, as `riemlab figures` writes the paper's.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "scenes/figures/figure_renderer.hpp"
#include "scenes/figures/figure_writer.hpp"
#include "app/show/show_figure.hpp"
#include "app/show/show_layout.hpp"
#include "engine/errors.hpp"
#include "engine/io/output_file.hpp"
#include "render/scene.hpp"

namespace riemlab::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kShowUsage =
    "usage: riemlab show MODEL.json [--data DEMOS.csv] [--manifold M]\n"
    "                    [--reproduction OUT.csv|OUT.json] [--inputs F,...] [--frames FRAMES.json]\n"
    "                    [--steps N] -o FIG.png [--svg] [--size WxH]\n"
    "\n"
    "One figure that explains a fitted model (docs/commands.md): a panel per factor of its\n"
    "manifold, up to 8 (R^n: charts against the input; S^2: a sphere; S^3: orientation frames),\n"
    "with the data, the components and the reproduction. Writes FIG.png and FIG.json (the\n"
    "numbers shown).\n"
    "\n"
    "  --data DEMOS.csv     the demonstrations (docs/data-format.md), on the model's manifold\n"
    "  --manifold M         the demonstrations' manifold, if their file does not say (must be\n"
    "                       the model's)\n"
    "  --reproduction FILE  a reproduction written by riemlab reproduce; default: GMR on factor 0\n"
    "                       (R1) over the data's range\n"
    "  --inputs F,...       the input factors of a CSV reproduction (default 0)\n"
    "  --frames FILE        a TP-GMM: a new situation's frames (reproduced there), or the\n"
    "                       demonstrations' frames (each frame's model with its local data)\n"
    "  --steps N            steps of the default reproduction, 2 to 10000 (default 100)\n"
    "  -o, --out FIG.png    the picture; FIG.json is written beside it\n"
    "  --svg                also FIG.svg (text and charts as vectors)\n"
    "  --size WxH           the picture's size (default 1024 per panel a side), 32 to 8192\n";

struct ShowArguments {
  show::ShowFiles files;
  int steps = 100;
  std::string out;
  bool svg = false;
  std::optional<cli::Size> size;
  bool help = false;
};

ShowArguments parse_show_arguments(Args all) {
  ShowArguments o;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    const auto value = [&] { return std::string(args.value()); };
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--data") {
      o.files.data = value();
    } else if (a == "--manifold") {
      o.files.manifold = value();
      try {
        (void)Manifold::parse(*o.files.manifold);
      } catch (const DimensionError& e) {
        throw cli::UsageError("--manifold: " + std::string(e.what()));
      }
    } else if (a == "--reproduction") {
      o.files.reproduction = value();
      if (!o.files.reproduction->ends_with(".csv") && !o.files.reproduction->ends_with(".json"))
        throw cli::UsageError("--reproduction: expected a .csv or .json file of riemlab reproduce, got '" +
                              *o.files.reproduction + "'");
    } else if (a == "--inputs") {
      o.files.inputs.clear();
      const std::string list = value();
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        o.files.inputs.push_back(cli::parse_integer(a, std::string_view(list).substr(start, end - start), 0, kMaxFactors - 1));
        start = end + 1;
      }
    } else if (a == "--frames") {
      o.files.frames = value();
    } else if (a == "--steps") {
      o.steps = cli::parse_integer(a, args.value(), 2, 10000);
    } else if (a == "-o" || a == "--out") {
      o.out = value();
    } else if (a == "--svg") {
      o.svg = true;
    } else if (a == "--size") {
      o.size = cli::parse_size(a, args.value(), 32, render::kMaxImageSide);
    } else if (!a.starts_with("-") && o.files.model.empty()) {
      o.files.model = std::string(a);
    } else {
      throw cli::unknown_argument(a);
    }
  }
  if (o.files.model.empty()) throw cli::UsageError("no model file given (MODEL.json)");
  if (o.out.empty()) throw cli::UsageError("no output given (-o FIG.png)");
  if (!o.out.ends_with(".png") || fs::path(o.out).stem().empty())
    throw cli::UsageError("-o: the picture must be a .png file, got '" + o.out + "'");
  if (o.size && static_cast<long long>(o.size->width) * o.size->height > render::kMaxImagePixels)
    throw cli::UsageError("--size: at most " + std::to_string(render::kMaxImagePixels) + " pixels, got " +
                          std::to_string(o.size->width) + "x" + std::to_string(o.size->height));
  return o;
}

std::string sibling(const std::string& png, const char* extension) {
  return (fs::path(png).parent_path() / (fs::path(png).stem().string() + extension)).string();
}

}  // namespace

void check_show_arguments(Args args) { (void)parse_show_arguments(args); }

int run_show(Args all) {
  const ShowArguments o = parse_show_arguments(all);
  if (o.help) {
    std::fputs(kShowUsage, stdout);
    return 0;
  }
  std::vector<io::NamedFile> inputs{{o.files.model, "the model"}};
  if (o.files.data) inputs.push_back({*o.files.data, "--data"});
  if (o.files.reproduction) inputs.push_back({*o.files.reproduction, "--reproduction"});
  if (o.files.frames) inputs.push_back({*o.files.frames, "--frames"});
  std::vector<io::NamedFile> outputs{{o.out, "-o"}, {sibling(o.out, ".json"), "the figure's numbers (FIG.json)"}};
  if (o.svg) outputs.push_back({sibling(o.out, ".svg"), "--svg"});
  io::check_outputs(outputs, inputs);

  show::ShowOptions options;
  options.name = fs::path(o.out).stem().string();
  options.steps = o.steps;
  const show::ShowInput input = show::with_reproduction(show::read_show_input(o.files), o.steps);
  figures::Figure fig = show::build_show_figure(input, options);
  const int width = o.size ? o.size->width : static_cast<int>(fig.design_height * fig.aspect);
  const int height = o.size ? o.size->height : static_cast<int>(fig.design_height);
  figures::FigureRenderer renderer;
  fig.numbers.set("renderer", renderer.renderer_numbers());
  fig.numbers.set("size", json::Value::Array{width, height});
  const render::Image image = renderer.draw(fig, width, height);
  const fs::path dir = fs::path(o.out).parent_path().empty() ? fs::path(".") : fs::path(o.out).parent_path();
  figures::write_figure(dir, fig, image);
  std::printf("wrote %s (%dx%d, %zu panels) and %s\n", o.out.c_str(), width, height, fig.panels.size(),
              sibling(o.out, ".json").c_str());
  if (o.svg) {
    figures::write_svg(dir, fig.name, renderer.draw_svg(fig, width, height));
    std::printf("wrote %s\n", sibling(o.out, ".svg").c_str());
  }
  return 0;
}

}  // namespace riemlab::app
