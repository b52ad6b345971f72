#include "app/gui/frame_times.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace riemlab::gui {

FrameTimeSummary summarise_frame_times(const std::vector<double>& milliseconds, int warm_up) {
  FrameTimeSummary s;
  if (static_cast<int>(milliseconds.size()) <= warm_up) warm_up = 0;
  std::vector<double> t(milliseconds.begin() + warm_up, milliseconds.end());
  if (t.empty()) return s;
  s.frames = static_cast<int>(t.size());
  s.mean_ms = std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(t.size());
  std::sort(t.begin(), t.end());
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(t.size())));
  s.p95_ms = t[std::min(t.size(), std::max<std::size_t>(rank, 1)) - 1];
  s.max_ms = t.back();
  return s;
}

std::string to_string(const FrameTimeSummary& s) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "frame time over %d frames: mean %.2f ms, p95 %.2f ms, max %.2f ms",
                s.frames, s.mean_ms, s.p95_ms, s.max_ms);
  return buffer;
}

}  // namespace riemlab::gui
