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
#include <set>
#include <utility>

#include "app/gui/explorer.hpp"
#include "app/gui/frame_times.hpp"
#include "app/gui/glfw_input.hpp"
#include "app/gui/imgui_platform.hpp"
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
  return {panel, 0, std::max(1, window_width - panel), std::max(1, window_height)};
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

void write_screenshot(const std::string& path, const render::Image& image, Explorer& explorer) {
  try {
    render::write_png(path, image);
    std::printf("riemlab gui: wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "riemlab gui: %s\n", e.what());
    (void)explorer;
  }
}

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
  const std::string scene_path = options.scene.value_or(default_scene_path());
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
    std::unique_ptr<render::OffscreenTarget> target;
    std::vector<double> frame_ms;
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
      platform.new_frame(width, height, frame == 0 ? 1.0 / 60.0 : dt, events);
      ImGui::NewFrame();
      explorer.frame(events, view);
      ImGui::Render();

      // The 3-D view: drawn into a 4x multisampled target exactly as `riemlab render` draws
      // offscreen, then copied beside the panel.
      if (!target || target->width() != view.width || target->height() != view.height) {
        target = std::make_unique<render::OffscreenTarget>(gl, render::TargetSpec{view.width, view.height});
      }
      const OutputRequests requests = explorer.take_output_requests();
      const bool last = options.frames && frame + 1 >= *options.frames;
      target->bind();
      if (!requests.view_screenshots.empty() || (last && options.screenshot)) {
        // The scene without the handles' rings: what `riemlab figures` draws.
        renderer.draw(explorer.scene_to_draw(view.height, false), explorer.camera(), view.viewport());
        last_view = target->read_rgba();
        for (const std::string& path : requests.view_screenshots) write_screenshot(path, last_view, explorer);
      }
      renderer.draw(explorer.scene_to_draw(view.height), explorer.camera(), view.viewport());
      GLint view_fbo = 0;
      target->bind();
      gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &view_fbo);
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      gl.Viewport(0, 0, width, height);
      gl.Disable(GL_SCISSOR_TEST);
      gl.ClearColor(0.95f, 0.95f, 0.96f, 1.0f);
      gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(view_fbo));
      const int y0 = height - view.y - view.height;  // GL's rows count from the bottom
      gl.BlitFramebuffer(0, 0, view.width, view.height, view.x, y0, view.x + view.width,
                         y0 + view.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      render::imgui_gl = &gl;
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      for (const std::string& path : requests.window_screenshots) {
        write_screenshot(path, read_window(gl, width, height), explorer);
      }
      if (last && options.window_shot) write_screenshot(*options.window_shot, read_window(gl, width, height), explorer);
      window.swap_buffers();
      frame_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());

      if (last || window.should_close() || explorer.quit_requested()) {
        if (options.screenshot) {
          if (last_view.rgba.empty()) {
            target->bind();
            renderer.draw(explorer.scene_to_draw(view.height, false), explorer.camera(), view.viewport());
            last_view = target->read_rgba();
          }
          write_screenshot(*options.screenshot, last_view, explorer);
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
                  target ? target->width() : 0, target ? target->height() : 0);
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui);
    return exit_code;
  }
}

}  // namespace riemlab::gui
