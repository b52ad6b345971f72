// The step between a ShowInput and the panels (show_prepare.cpp).
#pragma once

#include "app/show/show_drawn.hpp"
#include "app/show/show_figure.hpp"

namespace riemlab::show {

// What the panels draw. Throws DataError for a manifold that cannot be laid out, and the
// engine's errors of the explorer's conditioned point.
Drawn prepare_drawn(const ShowInput& input, const ShowOptions& options);

}  // namespace riemlab::show
