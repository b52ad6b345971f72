// Teaching mode on Fig. 3: the product of the figure's Gaussians by Gauss-Newton (eqs. 12-15),
// one iteration per step (teaching.hpp).
#pragma once

#include <optional>

#include "app/gui/figure_parameters.hpp"
#include "app/gui/teaching.hpp"

namespace riemlab::gui {

// The stepper of the product the figure declares (FigureFields::product), from its initial point;
// empty for fewer than two Gaussians.
std::optional<TeachingStepper> product_teaching(const FigureFields::ProductOf& subject);

}  // namespace riemlab::gui
