// `riemlab gui`: the interactive explorer (app/gui/). Parses the command line and runs the window
// loop; without a display it explains what to do instead and exits.
#include <cstdio>

#include "app/commands.hpp"
#include "app/gui/gui_app.hpp"
#include "app/gui/gui_options.hpp"

namespace riemlab::app {

void check_gui_arguments(Args args) { (void)gui::parse_gui_options(args); }

int run_gui(Args args) {
  const gui::GuiOptions options = gui::parse_gui_options(args);
  if (options.help) {
    std::fputs(gui::gui_usage(), stdout);
    return 0;
  }
  return gui::run_explorer(options);
}

}  // namespace riemlab::app
