#include "app/gui/gui_options.hpp"

#include <charconv>
#include <stdexcept>
#include <string>

namespace riemlab::gui {
namespace {

int parse_positive(std::string_view text, std::string_view what) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value <= 0) {
    throw std::invalid_argument(std::string(what) + " must be a positive integer, got '" +
                                std::string(text) + "'");
  }
  return value;
}

}  // namespace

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
         "  --size WxH             window size in pixels (default 1280x800)\n"
         "  --frames N             draw N frames, then exit (with the files below written)\n"
         "  --events FILE          replay a JSON list of input events (docs/gui.md)\n"
         "  --record-events FILE   write the live input as such a list when the window closes\n"
         "  --screenshot OUT.png   the 3-D view without the UI, at exit\n"
         "  --window-screenshot F  the whole window, UI included, at exit\n"
         "  --save-scene OUT.json  the edited scene file, at exit\n"
         "  --state OUT.json       the live numbers (means, covariances, convergence), at exit\n"
         "  --report-frame-times   print the mean, p95 and max frame time at exit\n";
}

GuiOptions parse_gui_options(app::Args args) {
  GuiOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) {
        throw std::invalid_argument("option " + std::string(arg) + " needs a value");
      }
      return std::string(args[++i]);
    };
    if (arg == "--help" || arg == "-h") {
      options.help = true;
    } else if (arg == "--scene") {
      options.scene = value();
    } else if (arg == "--size") {
      const std::string size = value();
      const std::size_t x = size.find('x');
      if (x == std::string::npos) {
        throw std::invalid_argument("--size must be WxH (e.g. 1280x800), got '" + size + "'");
      }
      options.width = parse_positive(std::string_view(size).substr(0, x), "--size width");
      options.height = parse_positive(std::string_view(size).substr(x + 1), "--size height");
    } else if (arg == "--frames") {
      options.frames = parse_positive(value(), "--frames");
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
      throw std::invalid_argument("unknown argument '" + std::string(arg) + "' (riemlab gui --help)");
    }
  }
  return options;
}

}  // namespace riemlab::gui
