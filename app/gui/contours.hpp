// Contour lines on the sphere: the figures' own (scenes/figures/sphere_contours.hpp), which the
// explorer's display settings draw too.
#pragma once

#include "scenes/figures/sphere_contours.hpp"

namespace riemlab::gui {
using figures::evenly_spaced_levels;
using figures::sphere_contours;
}  // namespace riemlab::gui
