#include "app/gui/gui_app.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>

#include "app/gui/explorer.hpp"
#include "app/gui/frame_times.hpp"
#include "app/gui/glfw_input.hpp"
#include "app/gui/imgui_platform.hpp"
#include "app/gui/scene_fingerprint.hpp"
#include "app/gui/scene_registry.hpp"
#include "render/glfw_window.hpp"
#include "render/image.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

namespace riemlab::gui {
namespace {

constexpr int kWarmUpFrames = 10;  // left out of the frame-time summary (shader JIT, first build)
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Replayed events, handed out frame by frame.
class ReplaySchedule {
 public:
  explicit ReplaySchedule(std::vector<InputEvent> events) {
    for (InputEvent& e : events) by_frame_[e.frame].push_back(std::move(e));
  }
  std::vector<InputEvent> take(int frame) {
    auto it = by_frame_.find(frame);
    if (it == by_frame_.end()) return {};
    std::vector<InputEvent> events = std::move(it->second);
    by_frame_.erase(it);
    return events;
  }
  int last_frame() const { return by_frame_.empty() ? -1 : by_frame_.rbegin()->first; }

 private:
  std::map<int, std::vector<InputEvent>> by_frame_;
};

// Dear ImGui 1.86 samples the mouse buttons once per frame: a press and a release of the same
// button in one frame would be lost. Such a release, and everything after it, waits a frame.
std::vector<InputEvent> split_clicks(std::vector<InputEvent> events, std::vector<InputEvent>& later) {
  std::vector<InputEvent> now;
  std::set<int> pressed;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const InputEvent& e = events[i];
    if (e.type == EventType::mouse_up && pressed.count(e.button)) {
      later.insert(later.end(), events.begin() + static_cast<std::ptrdiff_t>(i), events.end());
      return now;
    }
    if (e.type == EventType::mouse_down) pressed.insert(e.button);
    now.push_back(e);
  }
  return now;
}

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

// The window's back buffer, rows top-down.
render::Image read_window(const render::GlFunctions& gl, int width, int height) {
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * height * 4);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  render::Image image{width, height, std::vector<std::uint8_t>(bottom_up.size())};
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::copy_n(bottom_up.data() + static_cast<std::size_t>(height - 1 - y) * row, row,
                image.rgba.data() + static_cast<std::size_t>(y) * row);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

// Returns false (after saying why) if the file could not be written.
bool write_screenshot(const std::string& path, const render::Image& image) {
  try {
    render::write_png(path, image);
    std::printf("riemlab gui: wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riemlab gui: could not write the screenshot: %s\n", e.what());
    return false;
  }
}

// One framebuffer of the 3-D view, and the fingerprint of the scene it holds, so an unchanged
// view is not drawn again.
struct ViewTarget {
  std::unique_ptr<render::OffscreenTarget> target;
  std::optional<std::uint64_t> holds;

  void fit(const render::GlFunctions& gl, int width, int height, int samples) {
    if (target && target->width() == width && target->height() == height) return;
    render::TargetSpec spec{width, height};
    spec.samples = samples;
    target = std::make_unique<render::OffscreenTarget>(gl, spec);
    holds.reset();
  }
  void draw(render::Renderer& renderer, const render::Scene& scene, const render::Viewport& viewport) {
    const std::uint64_t print = scene_fingerprint(scene);
    if (holds == print) return;
    target->bind();
    renderer.draw(scene, scene.camera, viewport);
    holds = print;
  }
};

// Writes the files asked for at exit; returns false if one could not be written.
bool write_exit_files(const GuiOptions& options, Explorer& explorer, const GlfwInput& input) {
  bool ok = true;
  const auto attempt = [&](const std::string& what, auto&& write) {
    try {
      write();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "riemlab gui: could not write the %s: %s\n", what.c_str(), e.what());
      ok = false;
    }
  };
  if (options.save_scene) {
    attempt("scene", [&] {
      json::write_file_atomically(*options.save_scene, json::dump(explorer.model().to_json()) + "\n");
    });
  }
  if (options.state) {
    attempt("state", [&] { json::write_file_atomically(*options.state, json::dump(explorer.state()) + "\n"); });
  }
  if (options.record) {
    attempt("recorded events", [&] {
      json::write_file_atomically(*options.record, json::dump(events_to_json(input.recorded()), 1) + "\n");
    });
  }
  return ok;
}

}  // namespace

const char* no_display_message() {
  return "riemlab gui: no display (DISPLAY is unset), so the interactive explorer cannot open a "
         "window.\n"
         "  - for the paper's figures as images, no display needed:  riemlab figures --out figures\n"
         "  - to run the explorer headless, under a virtual X server:\n"
         "      xvfb-run -a -s \"-screen 0 1280x800x24\" riemlab gui --frames 100 --screenshot view.png\n";
}

int run_explorer(const GuiOptions& options) {
  if (!render::GlfwWindow::display_available()) {
    std::fputs(no_display_message(), stderr);
    return 1;
  }
  const std::string scene_path = options.scene ? *options.scene : default_scene_path();
  std::unique_ptr<SceneModel> model;
  try {
    model = open_scene_model(scene_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riemlab gui: cannot open the scene %s: %s\n", scene_path.c_str(), e.what());
    return 1;
  }
  ReplaySchedule replay(options.events ? read_event_file(*options.events) : std::vector<InputEvent>{});
  Explorer explorer(std::move(model), scene_path);

  render::GlfwWindow window(options.width, options.height, "riemlab explorer");
  const render::GlFunctions& gl = window.gl();
  glfwSwapInterval(options.frames ? 0 : 1);  // driven headless: as fast as it goes

  IMGUI_CHECKVERSION();
  ImGuiContext* imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui);
  ImGuiPlatform platform;
  set_style();
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    // The whole GL lifetime (renderer, targets) sits in this scope, before ImGui and the window
    // are torn down in reverse order of their making.
    render::Renderer renderer(gl);
    GlfwInput input(window.handle());
    ViewTarget quality;
    // Whole frame; panels + input + rebuild; 3-D view; copying it beside the panel; drawing the
    // panel; swapping (with --report-frame-times each part is finished before the next starts).
    std::vector<double> frame_ms, ui_ms, view_ms, blit_ms, panel_ms, swap_ms;
    std::vector<InputEvent> deferred;
    render::Image last_view;
    auto previous = std::chrono::steady_clock::now();
    int exit_code = 0;

    for (int frame = 0;; ++frame) {
      const auto start = std::chrono::steady_clock::now();
      std::vector<InputEvent> events = std::move(deferred);
      deferred.clear();
      for (InputEvent& e : input.poll(frame)) events.push_back(std::move(e));
      for (InputEvent& e : replay.take(frame)) events.push_back(std::move(e));
      events = split_clicks(std::move(events), deferred);

      const int width = window.framebuffer_width(), height = window.framebuffer_height();
      const ViewRect view = view_rect(width, height);
      const double dt = std::chrono::duration<double>(start - previous).count();
      previous = start;
      render::imgui_gl = &gl;
      ImGui_ImplOpenGL3_NewFrame();  // makes the font texture on the first frame
      platform.new_frame(width, height, frame == 0 ? 1.0 / 60.0 : dt, events);
      ImGui::NewFrame();
      explorer.frame(events, view);
      ImGui::Render();
      const auto ui_done = std::chrono::steady_clock::now();

      // The 3-D view, on the window's left: screenshots and the resting view are drawn into a 4x
      // multisampled target exactly as `riemlab figures` draws offscreen.
      quality.fit(gl, view.width, view.height, 4);
      const OutputRequests requests = explorer.take_output_requests();
      const bool last = options.frames && frame + 1 >= *options.frames;
      if (!requests.view_screenshots.empty() || (last && options.screenshot)) {
        // The scene without the handles' rings: what `riemlab figures` draws.
        quality.draw(renderer, explorer.scene_to_draw(view.viewport(), false), view.viewport());
        last_view = quality.target->read_rgba();
        for (const std::string& path : requests.view_screenshots) write_screenshot(path, last_view);
      }
      if (explorer.interacting()) {
        // Dragging: straight into the window's left part (its rows and the view's coincide, so
        // the renderer's viewport (0, 0, w, h) is the view), single-sample, redrawn every frame.
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        const render::Scene scene = explorer.scene_to_draw(view.viewport(), true);
        renderer.draw(scene, scene.camera, view.viewport());
        quality.holds.reset();
      } else {
        // Otherwise the 4x multisampled view, drawn only if it changed, copied into the window.
        quality.draw(renderer, explorer.scene_to_draw(view.viewport(), true), view.viewport());
      }
      if (options.report_frame_times) gl.Finish();  // to tell the view's share from the rest
      const auto view_done = std::chrono::steady_clock::now();
      if (!explorer.interacting()) {
        GLint view_fbo = 0;
        quality.target->bind();
        gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &view_fbo);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(view_fbo));
        gl.BlitFramebuffer(0, 0, view.width, view.height, 0, 0, view.width, view.height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
      }
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      gl.Viewport(0, 0, width, height);
      if (options.report_frame_times) gl.Finish();
      const auto blit_done = std::chrono::steady_clock::now();
      render::imgui_gl = &gl;
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (options.report_frame_times) gl.Finish();
      const auto panel_done = std::chrono::steady_clock::now();
      for (const std::string& path : requests.window_screenshots) {
        write_screenshot(path, read_window(gl, width, height));
      }
      if (last && options.window_shot && !write_screenshot(*options.window_shot, read_window(gl, width, height)))
        exit_code = 1;
      window.swap_buffers();
      const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
      frame_ms.push_back(ms(start, std::chrono::steady_clock::now()));
      ui_ms.push_back(ms(start, ui_done));
      view_ms.push_back(ms(ui_done, view_done));
      blit_ms.push_back(ms(view_done, blit_done));
      panel_ms.push_back(ms(blit_done, panel_done));
      swap_ms.push_back(ms(panel_done, std::chrono::steady_clock::now()));

      if (last || window.should_close() || explorer.quit_requested()) {
        if (options.screenshot) {
          if (last_view.rgba.empty()) {  // the window was closed before the last frame
            quality.draw(renderer, explorer.scene_to_draw(view.viewport(), false), view.viewport());
            last_view = quality.target->read_rgba();
          }
          if (!write_screenshot(*options.screenshot, last_view)) exit_code = 1;
        }
        if (!write_exit_files(options, explorer, input)) exit_code = 1;
        if (!explorer.error().empty()) std::printf("riemlab gui: last message: %s\n", explorer.error().c_str());
        break;
      }
    }
    if (options.report_frame_times) {
      std::printf("riemlab gui: %s (first %d frames left out; window %dx%d, view %dx%d)\n",
                  to_string(summarise_frame_times(frame_ms, kWarmUpFrames)).c_str(), kWarmUpFrames,
                  window.framebuffer_width(), window.framebuffer_height(),
                  quality.target ? quality.target->width() : 0,
                  quality.target ? quality.target->height() : 0);
      std::printf("riemlab gui:   %-34s %s\n", "panels + input + rebuild:",
                  to_string(summarise_frame_times(ui_ms, kWarmUpFrames)).c_str());
      const auto part = [&](const char* what, const std::vector<double>& t) {
        std::printf("riemlab gui:   %-34s %s\n", what, to_string(summarise_frame_times(t, kWarmUpFrames)).c_str());
      };
      part("3-D view (drawn if changed):", view_ms);
      part("copy of the view beside the panel:", blit_ms);
      part("ImGui panel drawn:", panel_ms);
      part("swap (Xvfb):", swap_ms);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui);
    return exit_code;
  }
}

}  // namespace riemlab::gui
