// Fuzz target: a figure configuration (assets/figures/NAME.json, docs/scene-format.md "Figure
// scenes") through its builder, picked by its "figure" member as the GUI picks it
// (app/gui/scene_registry.cpp), then every panel as `riemlab figures` fits it to a 1024x1024
// picture, through the headless drawing. Promises: a bad configuration is an exception with a
// message (what `riemlab figures` prints before exiting 1); a figure that builds draws only
// finite vertices. While fuzzing, a configuration that asks for more work than a budget is checked
// but not built (over_fuzzing_budget).
#include <exception>
#include <string>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figure_renderer.hpp"
#include "scenes/figures/figures.hpp"
#include "tests/fuzz/fuzz_target.hpp"
#include "tests/fuzz/headless_drawing.hpp"

namespace riemlab::fuzz {
namespace {

// Set when libFuzzer runs the target (LLVMFuzzerInitialize), not when inputs are replayed.
bool fuzzing = false;

// While fuzzing, every input must finish within libFuzzer's 3 s (tests/fuzz/run.sh) under the
// sanitizers, and the figures' own limits allow more work than that: fig7 runs its whole
// cross-validation (495 fits), and a toy example (fig5) of 50 demonstrations of 2,000 points is
// 100,000 points for EM. So the fuzzer builds a figure only when the work its parameters ask for
// is within a budget, the sizes below (a member left out means the figure's default); the fig5
// seeds in tests/fuzz/corpus/figure_config are the shipped configurations with 30 points per
// demonstration. Every other value, and the structure of the file, is fuzzed in full; a
// configuration over the budget is still checked (check_figure_config) but not built. The replay
// (ctest) builds every committed input whatever its size.
constexpr int kFuzzMaxToyPoints = 120;      // fig5: demonstrations x points_per_demonstration
constexpr int kFuzzMaxComponents = 3;       // fig5: GMM components
constexpr int kFuzzMaxReproduction = 200;   // fig5: reproduction_steps
constexpr int kFuzzMaxIterations = 1000;    // fig3: Gauss-Newton max_iterations
constexpr std::size_t kFuzzMaxStarts = 8;   // fig3b: Gauss-Newton starts

// The integer member `name` of `p`, or `otherwise` when it is absent or not an integer (the
// builder reports that).
long integer_or(const json::Value& p, const char* name, long otherwise) {
  const json::Value* v = p.find(name);
  if (v == nullptr || !v->is_number()) return otherwise;
  const double x = v->number();
  return x >= -1e9 && x <= 1e9 ? static_cast<long>(x) : 1000000000L;
}

// Why `config` of figure `name` is not built while fuzzing, or "" when it is.
std::string over_fuzzing_budget(std::string_view name, const json::Value& config) {
  if (name == "fig7") return "fig7 runs its whole cross-validation";
  if (!config.is_object() || !config.contains("parameters") || !config["parameters"].is_object())
    return "";
  const json::Value& p = config["parameters"];
  if (name.substr(0, 4) == "fig5") {
    if (integer_or(p, "demonstrations", 4) * integer_or(p, "points_per_demonstration", 100) > kFuzzMaxToyPoints)
      return "more than " + std::to_string(kFuzzMaxToyPoints) + " points";
    if (integer_or(p, "components", 3) > kFuzzMaxComponents)
      return "more than " + std::to_string(kFuzzMaxComponents) + " components";
    if (integer_or(p, "reproduction_steps", 100) > kFuzzMaxReproduction)
      return "more than " + std::to_string(kFuzzMaxReproduction) + " reproduction steps";
  }
  if (name.substr(0, 4) == "fig3") {
    if (integer_or(p, "max_iterations", 100) > kFuzzMaxIterations)
      return "more than " + std::to_string(kFuzzMaxIterations) + " Gauss-Newton iterations";
    if (p.contains("starts") && p["starts"].is_array() && p["starts"].size() > kFuzzMaxStarts)
      return "more than " + std::to_string(kFuzzMaxStarts) + " starts";
  }
  return "";
}

void start_fuzzing() {
  fuzzing = true;
  warm_up();
}

}  // namespace

std::string fuzz_outcome(std::string_view input) {
  figures::Figure figure;
  try {
    const json::Value config = json::parse(input, "fuzz.json");
    if (!config.is_object()) throw json::TypeError("fuzz.json: a scene file is a JSON object");
    const std::string name = config["figure"].string();
    const figures::FigureEntry* entry = figures::find_figure(name);
    if (entry == nullptr) throw json::TypeError("fuzz.json: no figure named '" + name + "'");
    figures::check_figure_config(config, name, "fuzz.json");
    if (fuzzing) {
      const std::string why = over_fuzzing_budget(name, config);
      if (!why.empty()) return "ok: " + name + " is not built while fuzzing (" + why + ")";
    }
    figure = figures::build_figure(*entry, config, "fuzz.json");
  } catch (const std::exception& e) {
    return error_outcome(e.what());
  }
  const int count = static_cast<int>(figure.panels.size());
  if (count < 1) broken_promise("a figure without panels");
  std::string drawn;
  for (int i = 0; i < count; ++i) {
    const figures::PanelRect rect = figures::panel_rect(count, i, 1024, 1024);
    const render::Scene scene = figures::fitted_for(figure.panels[static_cast<std::size_t>(i)],
                                                    rect.viewport, 1024);
    drawn += (i ? "; " : "") + draw_headless(scene, rect.viewport).summary();
  }
  return "ok: " + figure.name + ", " + std::to_string(count) + " panels: " + drawn;
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_INITIALIZE(riemlab::fuzz::start_fuzzing)
RIEMLAB_FUZZ_ENTRY_POINT
