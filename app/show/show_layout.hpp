// How a show figure is laid out (docs/commands.md, "riemlab show"): one panel per factor of the
// model's manifold, each drawn as its kind asks (R^n: a chart against the input; S^2: a sphere;
// S^3: orientation frames), in a grid filled row by row, for up to kMaxPanels panels. The input
// factor (time) is not a panel of its own: it is the horizontal axis of every chart.
#pragma once

#include <string>
#include <vector>

#include "engine/manifold/manifold.hpp"

namespace riemlab::show {

inline constexpr int kMaxPanels = 8;

enum class PanelKind { chart, sphere, orientation };

struct PanelPlan {
  int factor = 0;
  PanelKind kind = PanelKind::chart;
  // An S^3 panel: the R^3 factor just before it (else just after it), whose points place its
  // frames in space (a pose: position and orientation, as Fig. 8a); -1: the frames are set out
  // along the input instead.
  int position_factor = -1;
};

struct Layout {
  int axis = -1;  // the charts' horizontal axis: an R^1 factor, or -1 for the sample index
  std::vector<PanelPlan> panels;
  int columns = 1, rows = 1;
};

// The panels of every factor but `axis`, and their grid: 1 to 3 in a row, 4 as 2 x 2, 5-6 as
// 3 x 2, 7-8 as 4 x 2. Throws DataError naming the manifold and the count for more than
// kMaxPanels.
Layout plan_layout(const Manifold& m, int axis);

// "ℝ³", "S²", "S³": a factor's name as the figures write it.
std::string factor_symbol(const Manifold& m, int factor);

const char* kind_name(PanelKind kind);  // "chart", "sphere", "orientation"

}  // namespace riemlab::show
