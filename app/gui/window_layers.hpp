// The explorer window's two cached layers, each redrawn only when what it shows changed: the 3-D
// view at rest (4x multisampled, as `riemlab figures` draws) and ImGui's panel beside it. Each is
// kept with a 64-bit fingerprint of its content (gui/scene_fingerprint.hpp for the scene,
// draw_data_fingerprint for the panel).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include <imgui.h>

#include "render/gl_functions.hpp"
#include "render/image.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

namespace riemlab::gui {

// A fingerprint of what ImGui is about to draw (vertices, indices, commands, clip rectangles,
// textures): equal prints draw equal pixels, so an unchanged panel is not drawn again.
std::uint64_t draw_data_fingerprint(const ImDrawData& data);

// True if everything ImGui draws lies right of x = left (no tooltip, popup or hover label over
// the view): the panel can then be drawn into its own framebuffer once and copied in while only
// the view changes.
bool inside_panel(const ImDrawData& data, float left);

// The window's back buffer, rows top-down.
render::Image read_window(const render::GlFunctions& gl, int width, int height);

// The 4x multisampled 3-D view: screenshots, and the window's view at rest (its heatmaps baked at
// full size). Holds the fingerprint of the scene it shows, so it is drawn only when that changed.
struct QualityView {
  std::unique_ptr<render::OffscreenTarget> target;
  std::optional<std::uint64_t> holds;

  // Makes the target width x height (dropping what it held) unless it is.
  void fit(const render::GlFunctions& gl, int width, int height);
  // Draws (if changed) and resolves `scene`; `print` is its fingerprint.
  void draw(render::Renderer& renderer, const render::Scene& scene, std::uint64_t print,
            const render::Viewport& viewport);
};

// How often the panel is drawn while the view is dragged: the panel held is shown again until
// `interval` has passed since it was drawn (docs/gui.md: the panel follows a drag at ten frames a
// second), so that the rebuilds of a drag are not each also a panel drawn.
class PanelThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  explicit PanelThrottle(Clock::duration interval) : interval_(interval) {}

  // The fingerprint of the panel to show at `now`: `wanted`, or the one `held` while `dragging`
  // if it was drawn less than the interval before.
  std::uint64_t choose(std::optional<std::uint64_t> held, std::uint64_t wanted, bool dragging,
                       Clock::time_point now) {
    if (dragging && held && now - drawn_at_ < interval_) return *held;
    if (held != wanted) drawn_at_ = now;
    return wanted;
  }

 private:
  Clock::duration interval_;
  Clock::time_point drawn_at_;
};

// The panel drawn by ImGui into a framebuffer of its own (single-sample), with the fingerprint of
// the draw data it holds.
struct PanelView {
  std::unique_ptr<render::OffscreenTarget> target;
  std::optional<std::uint64_t> holds;

  // Draws (if changed) the panel, the window's columns [left, left + width), then copies it in.
  void draw_and_copy(const render::GlFunctions& gl, ImDrawData& data, std::uint64_t print,
                     int left, int width, int height);
};

}  // namespace riemlab::gui
