// Fig. 3's third view in the explorer: the difference of its first two heatmaps (the true
// log-likelihood of a product of Gaussians and its Gaussian approximation, eqs. 12-15).
#pragma once

#include "render/scene.hpp"
#include "scenes/figures/figure.hpp"

namespace riemlab::gui {

// Whether the figure's first two panels are heatmaps of sums of terms whose difference is one.
bool has_difference(const figures::Figure& figure);

// The second panel showing left minus right on a colour range symmetric around 0; requires
// has_difference(figure).
render::Scene difference_panel(const figures::Figure& figure);

}  // namespace riemlab::gui
