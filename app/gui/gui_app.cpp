#include "app/gui/gui_app.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

#include "app/gui/data_model.hpp"
#include "app/gui/explorer.hpp"
#include "app/gui/frame_times.hpp"
#include "app/gui/glfw_input.hpp"
#include "app/gui/imgui_platform.hpp"
#include "app/gui/replay_schedule.hpp"
#include "app/gui/scene_fingerprint.hpp"
#include "app/gui/scene_registry.hpp"
#include "app/gui/session_files.hpp"
#include "app/gui/window_layers.hpp"
#include "render/glfw_window.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

namespace riemlab::gui {
namespace {

constexpr int kWarmUpFrames = 10;  // left out of the frame-time summary (shader JIT, first build)
// After a frame that changed something, this many frames run without waiting for input: ImGui
// settles (a key pressed in one frame is released in the next, auto-sized windows appear a frame
// late, hover states follow the cursor).
constexpr int kSettleFrames = 3;
// Idle, the loop sleeps in glfwWaitEventsTimeout until input arrives, waking at most this often
// (ImGui's timers: a text cursor's blink, tooltips).
constexpr double kIdleWaitSeconds = 0.5;
// While the view is dragged (a handle, an orbit), the panel beside it is drawn again at most this
// often: its live numbers and the dragged mean's fields change at every step of a drag, and
// under a software renderer drawing ImGui's panel costs about 3 ms (docs/development.md).
constexpr auto kDragPanelInterval = std::chrono::milliseconds(100);

// Set by GLFW when the window's contents were lost (exposed, resized): redraw even if unchanged.
std::atomic<bool> g_window_damaged{false};
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

ViewRect view_rect(int window_width, int window_height) {
  const int panel = Explorer::panel_width(window_width);
  return {0, 0, std::max(1, window_width - panel), std::max(1, window_height)};
}

void set_style() {
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.WindowBorderSize = 0.0f;
  style.FrameRounding = 3.0f;
  style.ItemSpacing = ImVec2(8.0f, 5.0f);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.95f, 0.95f, 0.96f, 1.0f);
  ImGuiIO& io = ImGui::GetIO();
  if (std::filesystem::exists(kFontFile)) io.Fonts->AddFontFromFileTTF(kFontFile, 16.0f);
}

}  // namespace

const char* no_display_message() {
  return "riemlab gui: no display (DISPLAY is unset), so the interactive explorer cannot open a "
         "window.\n"
         "  - for the paper's figures as images, no display needed:  riemlab figures --out figures\n"
         "  - to run the explorer headless, under a virtual X server:\n"
         "      xvfb-run -a -s \"-screen 0 1280x800x24\" riemlab gui --frames 100 --screenshot view.png\n";
}

namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// One run of the explorer's window: the frame loop and what it keeps from frame to frame. The
// GL objects (renderer, targets) live here, made after the window's context and ImGui's back end
// and destroyed before them.
class Session {
 public:
  Session(const GuiOptions& options, Explorer& explorer, render::GlfwWindow& window, ReplaySchedule& replay)
      : options_(options), explorer_(explorer), window_(window), gl_(window.gl()), replay_(replay),
        renderer_(gl_), input_(window.handle()) {}

  // Runs frames until the last (--frames), a close or a quit; returns the exit status.
  int run() {
    for (int frame = 0;; ++frame)
      if (!step(frame)) break;
    if (options_.report_frame_times) print_frame_report();
    return exit_code_;
  }

 private:
  // This frame's input: what was deferred, the window's, the replayed; clicks split over frames.
  std::vector<InputEvent> gather_events(int frame) {
    std::vector<InputEvent> events = std::move(deferred_);
    deferred_.clear();
    for (InputEvent& e : input_.poll(frame)) events.push_back(std::move(e));
    for (InputEvent& e : replay_.take(frame)) events.push_back(std::move(e));
    return split_clicks(std::move(events), deferred_);
  }

  // A screenshot asked for during the session (S, the View button, an event's command): a failure
  // shows in the panel and makes the exit status 1; the session goes on.
  void session_screenshot(const std::string& path, const render::Image& image) {
    const std::string failure = write_screenshot(path, image);
    if (failure.empty()) return;
    explorer_.report_output_failure(failure);
    exit_code_ = 1;
  }

  // The scene without the handles' rings (what `riemlab figures` draws), kept as last_view_.
  void capture_plain_view(const ViewRect& view) {
    const render::Scene plain = explorer_.scene_to_draw(view.viewport(), false);
    quality_.draw(renderer_, plain, scene_fingerprint(plain), view.viewport());
    last_view_ = quality_.target->read_rgba();
  }

  bool step(int frame) {
    // Idle (nothing changed for a few frames, no replayed events to come, not driven frame by
    // frame with --frames): sleep until input arrives.
    const bool replay_pending = replay_.last_frame() >= frame || !deferred_.empty();
    if (!options_.frames && !replay_pending && settle_ == 0 && !explorer_.busy()) glfwWaitEventsTimeout(kIdleWaitSeconds);
    // The last frame of a --frames run shows the outcome of work still running (a refit).
    if (options_.frames && frame + 1 >= *options_.frames && explorer_.busy()) explorer_.finish_work();
    const auto start = Clock::now();
    const double start_cpu = process_cpu_ms();
    std::vector<InputEvent> events = gather_events(frame);
    FrameRecord record;
    record.input = !events.empty();

    const int width = window_.framebuffer_width(), height = window_.framebuffer_height();
    const ViewRect view = view_rect(width, height);
    const double dt = std::chrono::duration<double>(start - previous_).count();
    previous_ = start;
    render::imgui_gl = &gl_;
    ImGui_ImplOpenGL3_NewFrame();  // makes the font texture on the first frame
    platform_.new_frame(width, height, frame == 0 ? 1.0 / 60.0 : dt, events);
    ImGui::NewFrame();
    explorer_.frame(events, view);
    ImGui::Render();

    const OutputRequests requests = explorer_.take_output_requests();
    const bool last = options_.frames && frame + 1 >= *options_.frames;
    quality_.fit(gl_, view.width, view.height);
    if (!requests.view_screenshots.empty() || (last && options_.screenshot)) {
      capture_plain_view(view);
      for (const std::string& path : requests.view_screenshots) session_screenshot(path, last_view_);
    }
    draw_if_changed(view, width, height, requests, last, start, record);
    record.total_ms = ms_between(start, Clock::now());
    record.cpu_ms = process_cpu_ms() - start_cpu;
    frames_.push_back(record);

    if (last || window_.should_close() || explorer_.quit_requested()) {
      finish(view);
      return false;
    }
    return true;
  }

  // Draws the window if what it would show changed (or a window screenshot is due): the view (at
  // rest the 4x multisampled one; while dragging single-sample, straight into the window), then
  // the panel over its part.
  void draw_if_changed(const ViewRect& view, int width, int height, const OutputRequests& requests,
                       bool last, Clock::time_point start, FrameRecord& record) {
    const render::Scene scene = explorer_.scene_to_draw(view.viewport(), true);
    const std::uint64_t view_print = scene_fingerprint(scene);
    const std::uint64_t panel_print = draw_data_fingerprint(*ImGui::GetDrawData());
    const bool resting = !explorer_.interacting();
    const bool wants_window_shot = !requests.window_screenshots.empty() || (last && options_.window_shot);
    const bool changed = g_window_damaged.exchange(false) || width != shown_width_ ||
                         height != shown_height_ || view_print != shown_view_ ||
                         resting != shown_resting_ || panel_print != shown_panel_;
    const auto ui_done = Clock::now();
    const double ui_cpu = process_cpu_ms();
    record.ui_ms = ms_between(start, ui_done);
    if (!changed && !wants_window_shot) {
      if (settle_ > 0) --settle_;
      return;
    }
    record.drawn = true;
    settle_ = kSettleFrames;
    // The view, in the window's left part: its rows and the view's coincide, so the renderer's
    // viewport (0, 0, w, h) is the view. The renderer clears the whole window; ImGui then draws
    // the panel over its part.
    if (resting) {
      quality_.draw(renderer_, scene, view_print, view.viewport());
      quality_.target->blit_to(0, view.x, height - view.y - view.height);
    } else {  // a field changed by the drag is baked as a draft (Renderer::set_interactive)
      gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
      renderer_.set_interactive(true);
      renderer_.draw(scene, scene.camera, view.viewport());
      renderer_.set_interactive(false);
    }
    if (options_.report_frame_times) gl_.Finish();  // to tell the view's share from the rest
    const auto view_done = Clock::now();
    const double view_cpu = process_cpu_ms();
    const std::uint64_t panel_shown = draw_panel(view, width, height, panel_print);
    if (options_.report_frame_times) gl_.Finish();
    const auto panel_done = Clock::now();
    record.view_cpu_ms = view_cpu - ui_cpu;
    record.panel_cpu_ms = process_cpu_ms() - view_cpu;
    for (const std::string& path : requests.window_screenshots)
      session_screenshot(path, read_window(gl_, width, height));
    if (last && options_.window_shot &&
        !write_screenshot(*options_.window_shot, read_window(gl_, width, height)).empty())
      exit_code_ = 1;
    window_.swap_buffers();
    shown_view_ = view_print;
    shown_panel_ = panel_shown;
    shown_resting_ = resting;
    shown_width_ = width;
    shown_height_ = height;
    record.view_ms = ms_between(ui_done, view_done);
    record.panel_ms = ms_between(view_done, panel_done);
    record.swap_ms = ms_between(panel_done, Clock::now());
  }

  // ImGui's panel: from its own framebuffer while everything it draws lies in it (while the view
  // is dragged, redrawn there at most every kDragPanelInterval), else straight. Returns the
  // fingerprint of the panel shown.
  std::uint64_t draw_panel(const ViewRect& view, int width, int height, std::uint64_t panel_print) {
    ImDrawData& draw_data = *ImGui::GetDrawData();
    if (inside_panel(draw_data, static_cast<float>(view.width))) {
      const std::uint64_t print =
          panel_throttle_.choose(panel_.holds, panel_print, explorer_.interacting(), Clock::now());
      panel_.draw_and_copy(gl_, draw_data, print, view.width, width - view.width, height);
      return print;
    }
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl_.Viewport(0, 0, width, height);
    render::imgui_gl = &gl_;
    ImGui_ImplOpenGL3_RenderDrawData(&draw_data);
    return panel_print;
  }

  // At exit: the screenshot of the view, the files asked for, the last message.
  void finish(const ViewRect& view) {
    if (options_.screenshot) {
      if (last_view_.rgba.empty()) capture_plain_view(view);  // closed before the last frame
      if (!write_screenshot(*options_.screenshot, last_view_).empty()) exit_code_ = 1;
    }
    if (!write_exit_files(options_, explorer_, input_)) exit_code_ = 1;
    if (!explorer_.error().empty()) std::printf("riemlab gui: last message: %s\n", explorer_.error().c_str());
  }

  void print_frame_report() const {
    int drawn = 0;
    for (const FrameRecord& f : frames_) drawn += f.drawn;
    std::printf("riemlab gui: %zu frames, %d drawn (first %d left out below; window %dx%d, view %dx%d)\n",
                frames_.size(), drawn, kWarmUpFrames, window_.framebuffer_width(),
                window_.framebuffer_height(), quality_.target ? quality_.target->width() : 0,
                quality_.target ? quality_.target->height() : 0);
    for (const std::string& line : frame_report(frames_, kWarmUpFrames)) std::printf("riemlab gui: %s\n", line.c_str());
  }

  const GuiOptions& options_;
  Explorer& explorer_;
  render::GlfwWindow& window_;
  const render::GlFunctions& gl_;
  ReplaySchedule& replay_;
  ImGuiPlatform platform_;
  render::Renderer renderer_;
  GlfwInput input_;
  QualityView quality_;
  PanelView panel_;
  std::vector<FrameRecord> frames_;
  std::vector<InputEvent> deferred_;
  render::Image last_view_;
  // What the window shows: the fingerprints of its view and panel, its size, whether its view is
  // the resting (4x) one. A frame that would draw the same draws nothing.
  std::optional<std::uint64_t> shown_view_, shown_panel_;
  bool shown_resting_ = false;
  int shown_width_ = -1, shown_height_ = -1;
  int settle_ = kSettleFrames;
  Clock::time_point previous_ = Clock::now();
  PanelThrottle panel_throttle_{kDragPanelInterval};
  int exit_code_ = 0;
};

}  // namespace

int run_explorer(const GuiOptions& options) {
  if (!render::GlfwWindow::display_available()) {
    std::fputs(no_display_message(), stderr);
    return 1;
  }
  const std::string scene_path = options.data ? *options.data : options.scene ? *options.scene : default_scene_path();
  std::unique_ptr<SceneModel> model;
  try {
    model = options.data ? open_data_model(options) : open_scene_model(scene_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riemlab gui: cannot open %s %s: %s\n", options.data ? "the data" : "the scene",
                 scene_path.c_str(), e.what());
    return 1;
  }
  ReplaySchedule replay(options.events ? read_event_file(*options.events) : std::vector<InputEvent>{});
  Explorer explorer(std::move(model), scene_path);

  render::GlfwWindow window(options.width, options.height, "riemlab explorer");
  glfwSwapInterval(options.frames ? 0 : 1);  // driven headless: as fast as it goes

  IMGUI_CHECKVERSION();
  ImGuiContext* imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui);
  int exit_code = 0;
  {
    set_style();
    ImGui_ImplOpenGL3_Init("#version 330 core");
    glfwSetWindowRefreshCallback(window.handle(), [](GLFWwindow*) { g_window_damaged = true; });
    Session session(options, explorer, window, replay);
    exit_code = session.run();
    ImGui_ImplOpenGL3_Shutdown();
  }
  ImGui::DestroyContext(imgui);
  return exit_code;
}

}  // namespace riemlab::gui
