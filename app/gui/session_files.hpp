// The files a session of `riemlab gui` writes: screenshots (S, the View button, --screenshot) and,
// at exit, the scene, model, state and recorded events its options ask for.
#pragma once

#include <string>

#include "app/gui/explorer.hpp"
#include "app/gui/glfw_input.hpp"
#include "app/gui/gui_options.hpp"
#include "render/image.hpp"

namespace riemlab::gui {

// Writes `image` as a PNG; returns why it could not be written (also said on stderr), or "".
std::string write_screenshot(const std::string& path, const render::Image& image);

// Writes the files asked for at exit (--save-scene, --save-model, --state, --record); returns
// false if one could not be written (each failure said on stderr, the others still written).
bool write_exit_files(const GuiOptions& options, Explorer& explorer, const GlfwInput& input);

}  // namespace riemlab::gui
