#include "engine/bimanual/box_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/errors.hpp"

namespace riemlab::bimanual {

double quantile_of_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw DataError("quantile: no values");
  if (!(p >= 0.0 && p <= 1.0))
    throw DataError("quantile: p = " + format(p) + " is not in [0, 1]");
  const double position = p * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  if (below + 1 >= sorted.size()) return sorted.back();
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
}

BoxStatistics box_statistics(std::span<const double> values) {
  if (values.empty()) throw DataError("box statistics: no values");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw DataError("box statistics: value " + std::to_string(i) + " is " + format(values[i]));
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());

  BoxStatistics box;
  box.count = sorted.size();
  box.minimum = sorted.front();
  box.maximum = sorted.back();
  box.lower_quartile = quantile_of_sorted(sorted, 0.25);
  box.median = quantile_of_sorted(sorted, 0.5);
  box.upper_quartile = quantile_of_sorted(sorted, 0.75);
  const double iqr = box.interquartile_range();
  const double low_fence = box.lower_quartile - kWhiskerReach * iqr;
  const double high_fence = box.upper_quartile + kWhiskerReach * iqr;
  const double low_far = box.lower_quartile - kFarOutlierReach * iqr;
  const double high_far = box.upper_quartile + kFarOutlierReach * iqr;

  // Whiskers: the extreme values inside the fences (the box itself is always inside).
  box.lower_whisker = box.lower_quartile;
  box.upper_whisker = box.upper_quartile;
  for (double v : sorted) {
    if (v >= low_fence) box.lower_whisker = std::min(box.lower_whisker, v);
    if (v <= high_fence) box.upper_whisker = std::max(box.upper_whisker, v);
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (v < low_fence || v > high_fence)
      box.outliers.push_back({i, v, v < low_far || v > high_far});
  }
  std::stable_sort(box.outliers.begin(), box.outliers.end(),
                   [](const auto& a, const auto& b) { return a.value < b.value; });
  return box;
}

}  // namespace riemlab::bimanual
