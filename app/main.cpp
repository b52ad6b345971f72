// riemlab: one program, several subcommands (`riemlab help` lists them). Exit codes: 0 done,
// 1 an error while running (a malformed scene file, a non-converged estimate, ...), 2 a mistake on
// the command line.
#include <cstdio>
#include <exception>
#include <string_view>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "render/headless_context.hpp"

namespace {

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(riemlab::app::Args);
};

constexpr Command kCommands[] = {
    {"figures", "regenerate the paper's figures as PNG + JSON (riemlab figures --help)",
     riemlab::app::run_figures},
    {"gui", "the interactive explorer, on a figure or your data (--data); needs a display (--help)",
     riemlab::app::run_gui},
    {"render", "render a scene file to a PNG (riemlab render SCENE.json -o OUT.png)",
     riemlab::app::run_render},
    {"crossval", "bimanual pouring cross-validation, 495 splits (Fig. 7)",
     riemlab::app::run_crossval},
    {"bimanual-data", "write synthetic bimanual pouring demonstrations as CSV (--help)",
     riemlab::app::run_bimanual_data},
    {"fit", "fit a GMM (or TP-GMM) to your demonstrations, write a model file (--help)",
     riemlab::app::run_fit},
    {"reproduce", "GMR of a fitted model at given inputs, as CSV or JSON (--help)",
     riemlab::app::run_reproduce},
    {"show", "the figure of a fitted model, its data and reproduction (--help)",
     riemlab::app::run_show},
    {"manifold", "describe a manifold given by name, e.g. riemlab manifold R1xR3xS3",
     riemlab::app::run_manifold},
    {"demo-data", "write synthetic reach demonstrations on R1xR3xS3 and their frames (--help)",
     riemlab::app::run_demo_data},
    {"demo", "print a product of Gaussians and a conditioning on S^2 with their reports",
     riemlab::app::run_demo},
};

void print_usage(std::FILE* out) {
  std::fprintf(out, "usage: riemlab COMMAND [ARGS...]\n\ncommands:\n");
  for (const Command& c : kCommands) {
    std::fprintf(out, "  %-9.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    print_usage(stdout);
    std::printf("\n%s", riemlab::render::describe_headless_choice().c_str());
    return 0;
  }
  std::vector<std::string_view> args(argv + 2, argv + argc);
  for (const Command& c : kCommands) {
    if (c.name != name) continue;
    try {
      return c.run(args);
    } catch (const riemlab::cli::UsageError& e) {
      std::fprintf(stderr, "riemlab %.*s: %s\n(riemlab %.*s --help lists the options)\n",
                   static_cast<int>(name.size()), name.data(), e.what(),
                   static_cast<int>(name.size()), name.data());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "riemlab %.*s: error: %s\n", static_cast<int>(name.size()), name.data(),
                   e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "riemlab: unknown command '%.*s'\n\n", static_cast<int>(name.size()),
               name.data());
  print_usage(stderr);
  return 2;
}
