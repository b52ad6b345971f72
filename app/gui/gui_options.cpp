#include "app/gui/gui_options.hpp"

#include <string>

#include "app/cli/arguments.hpp"
#include "engine/errors.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab::gui {

const char* gui_usage() {
  return "usage: riemlab gui [--scene FILE] [--size WxH]\n"
         "                   [--frames N] [--events FILE] [--record-events FILE]\n"
         "                   [--screenshot OUT.png] [--window-screenshot OUT.png]\n"
         "                   [--save-scene OUT.json] [--state OUT.json] [--report-frame-times]\n"
         "       riemlab gui --data DEMOS.csv [--manifold M] [--model MODEL.json]\n"
         "                   [--frames FRAMES.json] [--components K] [--save-model OUT.json] ...\n"
         "\n"
         "The interactive explorer (GLFW + Dear ImGui). Needs a display; headless, run it under\n"
         "  xvfb-run -a -s \"-screen 0 1280x800x24\" riemlab gui ...\n"
         "or write the figures offscreen with `riemlab figures`.\n"
         "\n"
         "  --scene FILE           a scene file (assets/figures/*.json); default: the product heatmap\n"
         "  --size WxH             window size in pixels, 64 to 8192 a side (default 1280x800)\n"
         "  --frames N             draw N frames, then exit (with the files below written)\n"
         "  --events FILE          replay a JSON list of input events (docs/gui.md)\n"
         "  --record-events FILE   write the live input as such a list when the window closes\n"
         "  --screenshot OUT.png   the 3-D view without the UI, at exit\n"
         "  --window-screenshot F  the whole window, UI included, at exit\n"
         "  --save-scene OUT.json  the edited scene file, at exit\n"
         "  --state OUT.json       the live numbers (means, covariances, convergence), at exit\n"
         "  --report-frame-times   print the mean, p95 and max frame time at exit\n"
         "\n"
         "Your data (docs/gui.md): the panels of riemlab show, live: refit with another K, condition\n"
         "on the input, drag a TP-GMM's new frames, save the model.\n"
         "  --data DEMOS.csv       the demonstrations (docs/data-format.md)\n"
         "  --manifold M           their manifold, if the file's first line does not say\n"
         "  --model MODEL.json     a fitted model (riemlab fit); without it one is fitted at start\n"
         "  --frames FRAMES.json   the demonstrations' frames (a TP-GMM is fitted) or a new\n"
         "                         situation's (a value ending in .json; a number is --frames N)\n"
         "  --components K         the K of the first fit without --model, 1 to 1000 (default 4)\n"
         "  --save-model OUT.json  the model as it is at exit (Save and Ctrl+S write it too)\n";
}

std::vector<io::NamedFile> gui_outputs(const GuiOptions& options) {
  std::vector<io::NamedFile> files;
  const auto add = [&](const std::optional<std::string>& path, const char* role) {
    if (path) files.push_back({*path, role});
  };
  add(options.screenshot, "--screenshot");
  add(options.window_shot, "--window-screenshot");
  add(options.save_scene, "--save-scene");
  add(options.state, "--state");
  add(options.record, "--record-events");
  add(options.save_model, "--save-model");
  return files;
}

std::vector<io::NamedFile> gui_inputs(const GuiOptions& options, const std::string& scene) {
  std::vector<io::NamedFile> files;
  if (options.data) {
    files.push_back({*options.data, "the demonstrations (--data)"});
    if (options.model) files.push_back({*options.model, "the model (--model)"});
    if (options.task_frames) files.push_back({*options.task_frames, "the frames (--frames)"});
  } else {
    files.push_back({scene, "the scene file"});
  }
  if (options.events) files.push_back({*options.events, "the events file (--events)"});
  return files;
}

namespace {

// The data mode's options make sense with --data only, the scene's without it.
void check_mode(const GuiOptions& o) {
  if (!o.data) {
    const std::pair<bool, const char*> data_only[] = {{o.manifold.has_value(), "--manifold"}, {o.model.has_value(), "--model"},
                                                      {o.task_frames.has_value(), "--frames FRAMES.json"},
                                                      {o.save_model.has_value(), "--save-model"},
                                                      {o.components.has_value(), "--components"}};
    for (const auto& [given, name] : data_only)
      if (given) throw cli::UsageError(std::string(name) + " is for the data mode: give the demonstrations (--data DEMOS.csv)");
    return;
  }
  if (o.scene) throw cli::UsageError("--scene and --data: the explorer opens a scene file or your data, not both");
  if (o.save_scene) throw cli::UsageError("--save-scene: in the data mode the model is saved with --save-model");
  if (o.model && o.components) throw cli::UsageError("--components is the first fit's K; with --model there is none");
}

}  // namespace

GuiOptions parse_gui_options(app::Args all) {
  GuiOptions options;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view arg = args.next();
    const auto value = [&]() { return std::string(args.value()); };
    if (arg == "--help" || arg == "-h") {
      options.help = true;
    } else if (arg == "--scene") {
      options.scene = value();
    } else if (arg == "--size") {
      const cli::Size size = cli::parse_size(arg, args.value(), 64, 8192);
      options.width = size.width;
      options.height = size.height;
    } else if (arg == "--frames") {
      const std::string_view v = args.value();
      if (v.ends_with(".json")) options.task_frames = std::string(v);  // a frames file (the data mode)
      else {
        try {
          options.frames = cli::parse_integer(arg, v, 1, 10'000'000);
        } catch (const cli::UsageError& e) {
          throw cli::UsageError(std::string(e.what()) + " (or, in the data mode, a frames file FRAMES.json)");
        }
      }
    } else if (arg == "--data") {
      options.data = value();
    } else if (arg == "--manifold") {
      options.manifold = value();
      try {
        (void)Manifold::parse(*options.manifold);
      } catch (const DimensionError& e) {
        throw cli::UsageError("--manifold: " + std::string(e.what()));
      }
    } else if (arg == "--model") {
      options.model = value();
    } else if (arg == "--save-model") {
      options.save_model = value();
    } else if (arg == "--components") {
      options.components = cli::parse_integer(arg, args.value(), 1, 1000);
    } else if (arg == "--events") {
      options.events = value();
    } else if (arg == "--record-events") {
      options.record = value();
    } else if (arg == "--screenshot") {
      options.screenshot = value();
    } else if (arg == "--window-screenshot") {
      options.window_shot = value();
    } else if (arg == "--save-scene") {
      options.save_scene = value();
    } else if (arg == "--state") {
      options.state = value();
    } else if (arg == "--report-frame-times") {
      options.report_frame_times = true;
    } else {
      throw cli::unknown_argument(arg);
    }
  }
  check_mode(options);
  return options;
}

}  // namespace riemlab::gui
