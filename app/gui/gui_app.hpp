// The window loop of `riemlab gui`: a GLFW window, the renderer drawing the explorer's scene into
// the 3-D view, Dear ImGui's panel beside it (the loop of imgui's example_glfw_opengl3, with the
// GUI's own platform layer so that replayed input is handled like live input).
#pragma once

#include "app/gui/gui_options.hpp"

namespace riemlab::gui {

// The message printed when no display is available (names `riemlab figures` and xvfb-run).
const char* no_display_message();

// Runs the GUI; returns the process exit code.
int run_explorer(const GuiOptions& options);

}  // namespace riemlab::gui
