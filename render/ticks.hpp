// Axis and colour-bar ticks at round values: multiples of 1, 2 or 5 times a power of ten inside a
// range, all written with the same number of decimals and a true minus sign (U+2212), so that a
// reader sees -14, -12, ..., -2 rather than -15.8, -12.1, -8.42, -4.74, -1.06. Used by the
// overlay's colour bar and the SVG writer (colorbar_layout.hpp) and by the figures' charts.
#pragma once

#include <string>
#include <vector>

namespace riemlab::render {

struct Ticks {
  std::vector<double> values;  // ascending, inside [low, high]
  double step = 0.0;
  int decimals = 0;            // enough to write every multiple of step exactly
};

// The finest round step giving at most `most` ticks in [low, high] (and at least two where the
// range holds two multiples of a step). Empty for a range that is not finite or not increasing.
Ticks round_ticks(double low, double high, int most = 7);

// `value` with `decimals` decimals and U+2212 for a negative sign ("−0.5", never "-0").
std::string tick_label(double value, int decimals);

}  // namespace riemlab::render
