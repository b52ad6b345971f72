#include "app/gui/gui_options.hpp"

#include <string>

#include "app/cli/arguments.hpp"

namespace riemlab::gui {

const char* gui_usage() {
  return "usage: riemlab gui [--scene FILE] [--size WxH]\n"
         "                   [--frames N] [--events FILE] [--record-events FILE]\n"
         "                   [--screenshot OUT.png] [--window-screenshot OUT.png]\n"
         "                   [--save-scene OUT.json] [--state OUT.json] [--report-frame-times]\n"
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
         "  --report-frame-times   print the mean, p95 and max frame time at exit\n";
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
  return files;
}

std::vector<io::NamedFile> gui_inputs(const GuiOptions& options, const std::string& scene) {
  std::vector<io::NamedFile> files = {{scene, "the scene file"}};
  if (options.events) files.push_back({*options.events, "the events file (--events)"});
  return files;
}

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
      options.frames = cli::parse_integer(arg, args.value(), 1, 10'000'000);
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
  return options;
}

}  // namespace riemlab::gui
