// Fig. 7's boxplot drawn on a flat canvas (fig_bimanual_crossval.cpp), internal to the figures:
// the text (title, headings, notes, legend), the y axis at round values, the box in MATLAB's
// style as the paper's (Tukey's box, box_statistics.hpp), and every split's error beside it.
#pragma once

#include <string>

#include "scenes/figures/canvas.hpp"
#include "engine/bimanual/box_statistics.hpp"
#include "engine/bimanual/crossval.hpp"
#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::figures::detail {

inline const render::Color kBoxFill = render::rgba(0.88f, 0.92f, 1.0f);

// The far outliers, and whether their validation locations are absent from training (Sec. IV:
// "The far outliers ... correspond to combinations in which the workspace areas covered by the
// training set and validation set are disjoint").
struct OutlierCounts {
  int far = 0, far_disjoint = 0, near = 0, disjoint = 0;
  double far_low = 0.0, far_high = 0.0;
};

// The plot's place and its y axis: a round range holding every error.
struct BoxplotAxes {
  double lo = 0, hi = 1, step = 0.1;
  double L = 150, R = 990, T = 0, B = 0;
  double box_x = 0, strip_x = 0, half = 95;
  double py(double v) const { return B - (v - lo) / (hi - lo) * (B - T); }
};

// Text first: the title and headings at the top, the notes at the bottom, the legend two rows
// above them. Returns the legend's first row (the plot goes above it).
double draw_boxplot_text(Canvas& canvas, const bimanual::CrossvalResult& result,
                         const OutlierCounts& c, const std::string& data_path);

BoxplotAxes boxplot_axes(const bimanual::BoxStatistics& box, double legend_top);
void draw_boxplot_axes(Canvas& canvas, const BoxplotAxes& a);

// The box (blue box, red median, dashed whiskers), every outlier a red +, set apart sideways where
// they would stack (so that they can be counted), a far one circled (⊕); the far outliers named
// beside a bracket. Returns the outliers' marks.
json::Value draw_box(Canvas& canvas, const BoxplotAxes& a, const bimanual::BoxStatistics& box,
                     const OutlierCounts& c);

// Every split's error, spread sideways by a deterministic low-discrepancy jitter: orange where
// its validation locations are absent from training, circled red where it is a far outlier.
void draw_strip(Canvas& canvas, const BoxplotAxes& a, const bimanual::CrossvalResult& result);

}  // namespace riemlab::figures::detail
