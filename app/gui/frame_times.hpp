// Frame times of the window loop, summarised as mean, 95th percentile and maximum.
#pragma once

#include <string>
#include <vector>

namespace riemlab::gui {

struct FrameTimeSummary {
  int frames = 0;          // frames summarised (after the warm-up)
  double mean_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
};

// Leaves out the first `warm_up` frames (shader compilation, first builds).
FrameTimeSummary summarise_frame_times(const std::vector<double>& milliseconds, int warm_up);

std::string to_string(const FrameTimeSummary& summary);

}  // namespace riemlab::gui
