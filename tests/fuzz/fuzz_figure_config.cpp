// Fuzz target: a figure configuration (assets/figures/NAME.json, docs/scene-format.md "Figure
// scenes") through its builder, picked by its "figure" member as the GUI picks it
// (app/gui/scene_registry.cpp), then every panel as `riemlab figures` fits it to a 1024x1024
// picture, through the headless drawing. Promises: a bad configuration is an exception with a
// message (what `riemlab figures` prints before exiting 1); a figure that builds draws only
// finite vertices. fig7 is not built while fuzzing (too_slow_to_fuzz).
#include <exception>
#include <string>

#include "app/figures/figure_config.hpp"
#include "app/figures/figure_renderer.hpp"
#include "app/figures/figures.hpp"
#include "tests/fuzz/fuzz_target.hpp"
#include "tests/fuzz/headless_drawing.hpp"

namespace riemlab::fuzz {
namespace {

// Set when libFuzzer runs the target (LLVMFuzzerInitialize), not when inputs are replayed.
bool fuzzing = false;

// Figures whose builders take longer than the fuzzer's 1 s per input under the sanitizers even
// with their shipped configuration: fig7 runs its whole cross-validation (495 fits). The replay
// builds them; tests/fuzz/regressions/figure_config holds their bad configurations.
bool too_slow_to_fuzz(std::string_view name) { return name == "fig7"; }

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
    if (fuzzing && too_slow_to_fuzz(name)) return "ok: " + name + " is not built while fuzzing";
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
