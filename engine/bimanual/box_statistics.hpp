// The numbers a boxplot draws (Fig. 7), Tukey's convention:
//   box        lower quartile Q1, median, upper quartile Q3 (quantiles by linear interpolation
//              between order statistics, numpy's and matplotlib's default: the p-quantile of n
//              sorted values is at position p (n - 1))
//   whiskers   the most extreme values within 1.5 IQR of the box (IQR = Q3 - Q1)
//   outliers   the values beyond the whiskers, each with its index in the input; "far" outliers
//              are beyond 3 IQR.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace riemlab::bimanual {

inline constexpr double kWhiskerReach = 1.5;     // in IQRs from the box
inline constexpr double kFarOutlierReach = 3.0;  // in IQRs from the box

struct BoxStatistics {
  struct Outlier {
    std::size_t index = 0;  // position in the input (for cross-validation: the split index)
    double value = 0.0;
    bool far = false;       // beyond kFarOutlierReach IQRs
  };

  std::size_t count = 0;
  double minimum = 0.0;
  double lower_quartile = 0.0;
  double median = 0.0;
  double upper_quartile = 0.0;
  double maximum = 0.0;
  double lower_whisker = 0.0;
  double upper_whisker = 0.0;
  std::vector<Outlier> outliers;  // in increasing value

  double interquartile_range() const { return upper_quartile - lower_quartile; }
};

// The p-quantile (0 <= p <= 1) of values sorted in increasing order, by linear interpolation.
// Throws DataError for no values or p outside [0, 1].
double quantile_of_sorted(std::span<const double> sorted, double p);

// Throws DataError for no values or a non-finite value (naming its index).
BoxStatistics box_statistics(std::span<const double> values);

}  // namespace riemlab::bimanual
