#include "app/gui/frame_times.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>

#include <time.h>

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

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

std::vector<std::string> frame_report(const std::vector<FrameRecord>& frames, int warm_up) {
  const std::size_t skip = frames.size() > static_cast<std::size_t>(warm_up)
                               ? static_cast<std::size_t>(warm_up) : 0;
  const std::vector<FrameRecord> kept(frames.begin() + static_cast<std::ptrdiff_t>(skip), frames.end());
  const auto summary = [&](const std::function<bool(const FrameRecord&)>& which,
                           double FrameRecord::*part) {
    std::vector<double> t;
    for (const FrameRecord& f : kept)
      if (which(f)) t.push_back(f.*part);
    return t.empty() ? std::string("none") : to_string(summarise_frame_times(t, 0));
  };
  const auto all = [](const FrameRecord&) { return true; };
  const auto with_input = [](const FrameRecord& f) { return f.input; };
  const auto drawn = [](const FrameRecord& f) { return f.drawn; };
  const auto idle = [](const FrameRecord& f) { return !f.drawn; };
  const auto line = [](const char* what, const std::string& text) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "  %-34s ", what);
    return buffer + text;
  };
  std::vector<std::string> out;
  out.push_back(summary(all, &FrameRecord::total_ms));
  out.push_back(line("frames with input:", summary(with_input, &FrameRecord::total_ms)));
  out.push_back(line("frames drawn:", summary(drawn, &FrameRecord::total_ms)));
  if (std::none_of(kept.begin(), kept.end(), drawn)) {
    out.push_back(line("idle frames (nothing drawn):", summary(idle, &FrameRecord::total_ms)));
    out.push_back(line("idle frames, CPU time:", summary(idle, &FrameRecord::cpu_ms)));
    return out;
  }
  out.push_back(line("  CPU time (all threads):", summary(drawn, &FrameRecord::cpu_ms)));
  out.push_back(line("  input + panels + rebuild:", summary(drawn, &FrameRecord::ui_ms)));
  out.push_back(line("  3-D view:", summary(drawn, &FrameRecord::view_ms)));
  out.push_back(line("  3-D view, CPU time:", summary(drawn, &FrameRecord::view_cpu_ms)));
  out.push_back(line("  ImGui panel drawn:", summary(drawn, &FrameRecord::panel_ms)));
  out.push_back(line("  ImGui panel drawn, CPU time:", summary(drawn, &FrameRecord::panel_cpu_ms)));
  out.push_back(line("  swap (Xvfb):", summary(drawn, &FrameRecord::swap_ms)));
  out.push_back(line("idle frames (nothing drawn):", summary(idle, &FrameRecord::total_ms)));
  out.push_back(line("idle frames, CPU time:", summary(idle, &FrameRecord::cpu_ms)));
  return out;
}

}  // namespace riemlab::gui
