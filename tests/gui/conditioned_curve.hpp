// The explorer's conditioned curve ("explorer_conditioning" in its live numbers: a list of steps,
// each with the conditioned "mean" where one exists), compared with and without transport.
#pragma once

#include <algorithm>
#include <cstddef>

#include "engine/io/json.hpp"
#include "tests/support/reference.hpp"

namespace riemlab::test {

// The largest distance between the means of two curves of the same length, step by step (steps
// without a mean on either side are skipped).
inline double largest_mean_gap(const json::Value& curve_a, const json::Value& curve_b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < curve_a.size(); ++i) {
    if (!curve_a.at(i).contains("mean") || !curve_b.at(i).contains("mean")) continue;
    largest = std::max(largest,
                       (vec<3>(curve_a.at(i)["mean"]) - vec<3>(curve_b.at(i)["mean"])).norm());
  }
  return largest;
}

}  // namespace riemlab::test
