// Teaching mode on Fig. 3: the product of the figure's Gaussians by Gauss-Newton (eqs. 12-15),
// one iteration per step (teaching.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "app/gui/figure_parameters.hpp"
#include "app/gui/teaching.hpp"

namespace riemlab::gui {

// The stepper of the product of parameters.gaussians[i] from parameters.initial (else the first
// mean); empty for a figure other than fig3* or fewer than two Gaussians.
std::optional<TeachingStepper> product_teaching(std::string_view figure, const json::Value& config,
                                                const FigureParameters& parameters);

}  // namespace riemlab::gui
