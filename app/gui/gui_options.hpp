// The command line of `riemlab gui`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "engine/io/output_file.hpp"

namespace riemlab::gui {

struct GuiOptions {
  std::optional<std::string> scene;       // --scene FILE (default: the product-heatmap figure)
  int width = 1280, height = 800;         // --size WxH: the window
  std::optional<int> frames;              // --frames N: run N frames, then exit (headless driving)
  std::optional<std::string> events;      // --events FILE: replay a recorded list of input events
  std::optional<std::string> record;      // --record-events FILE: write live input as such a list
  std::optional<std::string> screenshot;  // --screenshot FILE: the 3-D view (no UI) at the end
  std::optional<std::string> window_shot; // --window-screenshot FILE: the whole window with UI
  std::optional<std::string> save_scene;  // --save-scene FILE: the edited scene file at the end
  std::optional<std::string> state;       // --state FILE: the live numbers as JSON at the end
  bool report_frame_times = false;        // --report-frame-times: print mean / p95 / max
  bool help = false;
  // The data mode (docs/gui.md, "Your data"): the explorer on a user's demonstrations.
  std::optional<std::string> data;        // --data DEMOS.csv
  std::optional<std::string> manifold;    // --manifold M
  std::optional<std::string> model;       // --model MODEL.json
  std::optional<std::string> task_frames; // --frames FRAMES.json (a value ending in .json)
  std::optional<std::string> save_model;  // --save-model OUT.json: the model file at the end
  std::optional<int> components;          // --components K: the first fit's, without --model
};

// Throws cli::UsageError (app/cli/arguments.hpp) naming the bad argument and its value.
GuiOptions parse_gui_options(app::Args args);

const char* gui_usage();

// The files given on the command line that the run writes (--screenshot, --save-scene, ...) and
// reads (the scene, --events), for io::check_outputs before the window opens. `scene` is the
// scene file opened (the default one without --scene).
std::vector<io::NamedFile> gui_outputs(const GuiOptions& options);
std::vector<io::NamedFile> gui_inputs(const GuiOptions& options, const std::string& scene);

}  // namespace riemlab::gui
