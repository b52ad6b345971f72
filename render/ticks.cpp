#include "render/ticks.hpp"

#include <cmath>
#include <cstdio>

namespace riemlab::render {
namespace {

// The decimals that write every multiple of `step` exactly (0.5: 1, 0.25: 2, 20: 0).
int decimals_for(double step) {
  for (int d = 0; d < 9; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return d;
  }
  return 9;
}

}  // namespace

Ticks round_ticks(double low, double high, int most) {
  Ticks t;
  if (!std::isfinite(low) || !std::isfinite(high) || !(high > low) || most < 2) return t;
  const double span = high - low;
  // From a step giving about `most` ticks upwards: 1, 2, 5, 10, 20, ... times a power of ten.
  double power = std::pow(10.0, std::floor(std::log10(span / most)));
  for (int guard = 0; guard < 40; ++guard, power *= 10.0) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double step = m * power;
      const double first = std::ceil(low / step - 1e-9), last = std::floor(high / step + 1e-9);
      const double count = last - first + 1.0;
      if (count > most) continue;
      t.step = step;
      t.decimals = decimals_for(step);
      for (double k = first; k <= last; k += 1.0) t.values.push_back(k * step == 0.0 ? 0.0 : k * step);
      return t;
    }
  }
  return t;
}

std::string tick_label(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value));
  const std::string digits = buffer;
  // Negative only if it does not print as zero.
  bool zero = true;
  for (char c : digits) zero = zero && (c == '0' || c == '.');
  return value < 0.0 && !zero ? "\u2212" + digits : digits;
}

}  // namespace riemlab::render
