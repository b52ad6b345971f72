// The figure of `riemlab show` (docs/commands.md): a fitted model explained at a glance, one
// panel per factor of its manifold (show_layout.hpp), drawn in the figures' style with the
// figures' machinery (scenes/figures/: panels, canvas, framing, style, renderer, SVG writer), and the
// numbers it shows. The explorer's data mode (app/gui/data_model.hpp) shows the same panels.
#pragma once

#include <optional>
#include <string>

#include "scenes/figures/figure.hpp"
#include "app/show/show_input.hpp"

namespace riemlab::show {

struct ShowOptions {
  std::string name = "show";     // the figure's name (FIG of FIG.png): its JSON's "figure"
  int steps = 100;               // of the default reproduction
  int marks = 12;                // at most this many tube ellipses / frames along a reproduction
  std::optional<double> condition_at;  // the explorer's slider: GMR at this input drawn too
};

// Throws DataError for a model that cannot be laid out (more than kMaxPanels factors to draw),
// and the engine's errors of the reproduction.
figures::Figure build_show_figure(const ShowInput& input, const ShowOptions& options = {});

// The default reproduction (show_input.hpp) filled in when the input has none: what
// build_show_figure draws. Returns the input with it, and its source named.
ShowInput with_reproduction(ShowInput input, int steps);

// The factor the charts are drawn against (show_layout.hpp, Layout::axis): the reproduction's
// input when it is one R^1 factor; without a reproduction factor 0 when it is R^1; else -1.
int axis_factor(const ShowInput& input);

}  // namespace riemlab::show
