// `riemlab gui`: the interactive explorer (app/gui/). Parses the command line, checks the files it
// names (an output that cannot be written fails now, not after the session), and runs the window
// loop; without a display it explains what to do instead and exits.
#include <cstdio>

#include "app/commands.hpp"
#include "app/gui/gui_app.hpp"
#include "app/gui/gui_options.hpp"
#include "app/gui/scene_registry.hpp"
#include "engine/io/assets.hpp"

namespace riemlab::app {

void check_gui_arguments(Args args) { (void)gui::parse_gui_options(args); }

int run_gui(Args args) {
  const gui::GuiOptions options = gui::parse_gui_options(args);
  if (options.help) {
    std::fputs(gui::gui_usage(), stdout);
    std::printf("\n%s", io::describe_asset_search().c_str());
    return 0;
  }
  const std::string scene = options.scene ? *options.scene : gui::default_scene_path();
  io::check_outputs(gui::gui_outputs(options), gui::gui_inputs(options, scene));
  return gui::run_explorer(options);
}

}  // namespace riemlab::app
