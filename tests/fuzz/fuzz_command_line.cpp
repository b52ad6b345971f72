// Fuzz target: the command line of every `riemlab` subcommand, read by its parser without running
// the command (app/commands.hpp, check_*_arguments). The input is the arguments separated by
// newlines, the subcommand's name first. Promises: a mistake is a cli::UsageError (exit code 2)
// whose message names an argument; nothing else escapes a parser.
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {
namespace {

struct Parser {
  std::string_view name;
  void (*check)(app::Args);
};

constexpr Parser kParsers[] = {
    {"demo", app::check_demo_arguments},         {"render", app::check_render_arguments},
    {"figures", app::check_figures_arguments},   {"gui", app::check_gui_arguments},
    {"crossval", app::check_crossval_arguments}, {"bimanual-data", app::check_bimanual_data_arguments},
    {"manifold", app::check_manifold_arguments}, {"fit", app::check_fit_arguments},
    {"reproduce", app::check_reproduce_arguments}, {"demo-data", app::check_demo_data_arguments},
};

}  // namespace

std::string fuzz_outcome(std::string_view input) {
  std::vector<std::string_view> words;
  for (std::size_t start = 0; start <= input.size();) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    words.push_back(input.substr(start, end - start));
    start = end + 1;
  }
  // A process's arguments hold no NUL byte.
  for (std::string_view& w : words) w = w.substr(0, w.find('\0'));
  const std::string_view command = words.front();
  const app::Args args(words.data() + 1, words.size() - 1);
  for (const Parser& p : kParsers) {
    if (p.name != command) continue;
    try {
      p.check(args);
    } catch (const cli::UsageError& e) {
      return error_outcome(e.what());
    }
    return "ok: " + std::string(command) + " with " + std::to_string(args.size()) + " arguments";
  }
  return "error: unknown command '" + std::string(command) + "'";
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_ENTRY_POINT
