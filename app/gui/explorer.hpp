// The explorer: the state of one GUI session and what input does to it. It owns the scene model
// (the parameters being edited), the camera, the display settings, the teaching mode and the
// messages shown to the user; the window loop (gui_app.cpp) owns GL, draws what scene_to_draw()
// returns into the 3-D view and ImGui's panels on top.
//
// One frame:  events -> ImGuiPlatform::new_frame -> ImGui::NewFrame -> Explorer::frame (panels,
// then the events ImGui did not take: camera, dragging, toggles, commands) -> rebuild if edited
// -> draw scene_to_draw() -> ImGui render -> swap.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/gui/display_settings.hpp"
#include "app/gui/input_event.hpp"
#include "app/gui/scene_model.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::gui {

// The 3-D view's rectangle in window pixels (the panel takes the rest).
struct ViewRect {
  int x = 0, y = 0, width = 1, height = 1;
  render::Viewport viewport() const { return {width, height}; }
  bool contains(double px, double py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

// Files the loop is asked to write after drawing this frame.
struct OutputRequests {
  std::vector<std::string> view_screenshots;    // the 3-D view, no UI
  std::vector<std::string> window_screenshots;  // the whole window
};

class Explorer {
 public:
  // `model` must build; `source` names where it came from (a path, or "built-in").
  Explorer(std::unique_ptr<SceneModel> model, std::string source);

  // Between ImGui::NewFrame and ImGui::Render: draws the panels and handles the frame's events.
  void frame(const std::vector<InputEvent>& events, const ViewRect& view);

  // The scene to draw now in the view, with its camera (scene.camera): the built scene with the
  // display settings and the teaching steps, and with `decorations` the rings of the draggable
  // handles (left out of screenshots, which show the scene as the headless renderer draws it).
  render::Scene scene_to_draw(const render::Viewport& view, bool decorations = true) const;
  const render::Camera& camera() const { return camera_; }
  OutputRequests take_output_requests();
  // The loop's word that a requested file could not be written: shown as an error, in the panel.
  void report_output_failure(std::string message) { report_error(std::move(message)); }
  bool quit_requested() const { return quit_; }
  // True while the mouse drags something (a point, the camera): the view is redrawn every frame.
  bool interacting() const { return drag_ != Drag::none; }
  // True while the model works between frames (a refit): the window keeps drawing its progress.
  bool busy() const { return model_->busy(); }
  // Waits for that work (the next frame takes its outcome).
  void finish_work() { model_->wait(); }

  // Actions, also reachable from the panels, the keys and replayed commands.
  bool open(const std::string& path);  // false (and an error shown) if it cannot be opened
  bool save(const std::string& path);
  void reset_view() { camera_ = home_camera_; }
  std::string camera_json() const;
  bool apply_toggle(const std::string& name, std::optional<bool> value);
  void teaching_step();
  void teaching_restart();

  // For tests and --state: the live numbers, camera, teaching steps and messages.
  json::Value state() const;
  const std::string& error() const { return error_; }
  const SceneModel& model() const { return *model_; }

  // Width of the side panel, in pixels, for a window `width` wide.
  static int panel_width(int window_width);

 private:
  void handle_view_event(const InputEvent& e, const ViewRect& view);
  void handle_key(const InputEvent& e);
  void handle_command(const InputEvent& e);
  void rebuild();  // after an edit: build, or restore the last model that built
  void set_model(std::unique_ptr<SceneModel> model, std::string source);
  void report_error(std::string message);
  void report_status(std::string message);
  std::vector<Handle> all_handles() const;
  // The camera as the view draws it (the model may widen the field of view of a narrow view).
  render::Camera shown_camera(const ViewRect& view) const;

  // panels.cpp
  void draw_panels(const ViewRect& view);
  void draw_scene_section();
  void draw_display_section();
  void draw_numbers_section();
  void draw_teaching_section();
  // The label of the handle under the cursor, or of the one dragged: its text and where it goes
  // (window pixels). Drawn by ImGui, or while dragged put in the view's scene (drag_label_).
  struct HandleLabel {
    std::string text;
    float x = 0.0f, y = 0.0f;
  };
  std::optional<HandleLabel> handle_label(const ViewRect& view) const;
  void draw_hover_label(const ViewRect& view);

  std::unique_ptr<SceneModel> model_;
  std::unique_ptr<SceneModel> last_good_;
  std::string source_;
  render::Scene built_;
  json::Value numbers_;
  bool dirty_ = false;

  render::Camera camera_;
  render::Camera home_camera_;
  int built_view_ = 0;  // SceneModel::view() of built_: another one starts from its own camera
  DisplaySettings display_;

  enum class Drag { none, orbit, pan, handle };
  Drag drag_ = Drag::none;
  int drag_button_ = 0;
  std::string drag_handle_;
  double last_x_ = 0.0, last_y_ = 0.0;
  double mouse_x_ = -1.0, mouse_y_ = -1.0;
  std::optional<render::Label> drag_label_;  // the dragged handle's, drawn with the view

  bool teaching_on_ = false;
  std::string teaching_error_;

  std::string error_;   // shown in red until the next successful action
  std::string status_;  // the last action's outcome
  std::string camera_text_;
  char open_path_[512] = {};
  char save_path_[512] = {};
  char shot_path_[512] = {};
  OutputRequests requests_;
  bool quit_ = false;
};

}  // namespace riemlab::gui
