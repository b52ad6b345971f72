// `riemlab gui`: the interactive explorer (app/gui/). Parses the command line and runs the window
// loop; without a display it explains what to do instead and exits.
#include <cstdio>
#include <exception>

#include "app/commands.hpp"
#include "app/gui/gui_app.hpp"
#include "app/gui/gui_options.hpp"

namespace riemlab::app {

int run_gui(Args args) {
  gui::GuiOptions options;
  try {
    options = gui::parse_gui_options(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riemlab gui: %s\n\n%s", e.what(), gui::gui_usage());
    return 2;
  }
  if (options.help) {
    std::fputs(gui::gui_usage(), stdout);
    return 0;
  }
  return gui::run_explorer(options);
}

}  // namespace riemlab::app
