// Contour lines of a scalar field on the unit sphere: marching squares on a latitude-longitude
// grid, crossings joined into polylines. Used by the figures (Fig. 3's contours of the true and
// the approximated log-likelihood) and by the explorer's display settings.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace riemlab::figures {

// `count` levels evenly inside (low, high), excluding the ends.
std::vector<float> evenly_spaced_levels(float low, float high, int count);

// The polylines where f(x) = level, for each level. `rows` x `2 * rows` grid cells.
std::vector<std::vector<Eigen::Vector3f>> sphere_contours(
    const std::function<float(const Eigen::Vector3f&)>& f, const std::vector<float>& levels,
    int rows = 90);

}  // namespace riemlab::figures
