// Fuzz target: a scene file (docs/scene-format.md) built into a render::Scene with the engine
// (scenes), then everything the renderer builds from it on the CPU: the flat batches and the
// overlay's draw lists (headless_drawing.hpp). Promises: a bad file is a json::ParseError,
// json::TypeError or scenes::SceneFileError (what `riemlab render` reports, naming the field); a
// file that builds is within the limits (scenes::check_drawable) and draws only finite vertices.
#include <string>

#include "scenes/scene_file.hpp"
#include "scenes/scene_limits.hpp"
#include "tests/fuzz/fuzz_target.hpp"
#include "tests/fuzz/headless_drawing.hpp"

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input) {
  scenes::SceneFile file;
  try {
    file = scenes::build_scene(json::parse(input, "fuzz.json"));
  } catch (const json::ParseError& e) {
    return error_outcome(e.what());
  } catch (const json::TypeError& e) {
    return error_outcome(e.what());
  } catch (const scenes::SceneFileError& e) {
    return error_outcome(e.what());
  }
  try {
    scenes::check_drawable(file.scene);
  } catch (const std::exception& e) {
    broken_promise(std::string("a scene that built is beyond the limits: ") + e.what());
  }
  const HeadlessDrawing drawn = draw_headless(file.scene, file.size);
  std::string heatmap;
  if (file.scene.sphere.heatmap) {
    heatmap = ", heatmap [" + std::to_string(file.scene.sphere.heatmap->low) + ", " +
              std::to_string(file.scene.sphere.heatmap->high) + "]";
  }
  return "ok: " + std::to_string(file.scene.polylines.size()) + " polylines, " +
         std::to_string(file.scene.charts.size()) + " charts" + heatmap + ", " + drawn.summary();
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_INITIALIZE(riemlab::fuzz::warm_up)
RIEMLAB_FUZZ_ENTRY_POINT
