// Frame times of the window loop, summarised as mean, 95th percentile and maximum; and the loop's
// per-frame record (what a frame did: drew the window or not, had input or not, and how long each
// part took), summarised by kind of frame for --report-frame-times.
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

// One pass of the window loop.
struct FrameRecord {
  bool input = false;  // events (live or replayed) were handled in it
  bool drawn = false;  // the window was redrawn and swapped (false: nothing had changed)
  double total_ms = 0.0;
  double ui_ms = 0.0;     // input, ImGui's panels, the explorer's frame (rebuilds included)
  double view_ms = 0.0;   // the 3-D view: drawn into the window, or the resting 4x view copied in
  double panel_ms = 0.0;  // ImGui's draw data drawn
  double swap_ms = 0.0;
  // CPU time of the whole process (llvmpipe's threads included) over the frame and over its view
  // and panel parts: on a shared machine these move less than the wall-clock times.
  double cpu_ms = 0.0, view_cpu_ms = 0.0, panel_cpu_ms = 0.0;
};

// CPU time used by the process so far, in milliseconds.
double process_cpu_ms();

// The report printed by --report-frame-times: every frame after the first `warm_up`, then the
// frames with input, the frames drawn (with their parts, wall and CPU time) and the idle frames
// (nothing drawn), one line each ("riemlab gui: ..." prefixed by the caller).
std::vector<std::string> frame_report(const std::vector<FrameRecord>& frames, int warm_up);

}  // namespace riemlab::gui
