#include "app/gui/explorer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include "app/gui/camera_controller.hpp"
#include "app/gui/camera_text.hpp"
#include "app/gui/scene_registry.hpp"

namespace riemlab::gui {

Explorer::Explorer(std::unique_ptr<SceneModel> model, std::string source) {
  set_model(std::move(model), std::move(source));
}

int Explorer::panel_width(int window_width) {
  return std::clamp(window_width / 3, 300, 400);
}

void Explorer::set_model(std::unique_ptr<SceneModel> model, std::string source) {
  built_ = model->build();  // throws: the caller keeps its current model
  numbers_ = model->numbers();
  last_good_ = model->clone();
  model_ = std::move(model);
  source_ = std::move(source);
  camera_ = home_camera_ = built_.camera;
  built_view_ = model_->view();
  drag_ = Drag::none;
  teaching_on_ = false;
  teaching_error_.clear();
  dirty_ = false;
}

void Explorer::report_error(std::string message) {
  error_ = std::move(message);
  status_.clear();
}

void Explorer::report_status(std::string message) {
  status_ = std::move(message);
  error_.clear();
}

bool Explorer::open(const std::string& path) {
  try {
    set_model(open_scene_model(path), path);
    report_status("opened " + path);
    return true;
  } catch (const std::exception& e) {
    report_error("could not open " + path + ": " + e.what() + " (the current scene is kept)");
    return false;
  }
}

void SceneModel::save(const std::string& path) const {
  json::write_file_atomically(path, json::dump(to_json()) + "\n");
}

bool Explorer::save(const std::string& path) {
  try {
    model_->save(path);
    report_status("saved " + path);
    return true;
  } catch (const std::exception& e) {
    report_error("could not save " + path + ": " + e.what());
    return false;
  }
}

std::string Explorer::camera_json() const { return camera_to_json_text(camera_); }

void Explorer::rebuild() {
  dirty_ = false;
  try {
    built_ = model_->build();
    if (model_->view() != built_view_) camera_ = home_camera_ = built_.camera;  // another panel
    built_view_ = model_->view();
    numbers_ = model_->numbers();
    last_good_ = model_->clone();
    if (!error_.empty() && error_.rfind("could not", 0) != 0) error_.clear();
  } catch (const std::exception& e) {
    report_error(std::string("edit not applied: ") + e.what());
    model_ = last_good_->clone();
  }
  if (teaching_on_) teaching_restart();
}

bool Explorer::apply_toggle(const std::string& name, std::optional<bool> value) {
  const auto set = [&](bool& flag) {
    flag = value.value_or(!flag);
    return true;
  };
  if (name == "tangent_planes") return set(display_.tangent_planes);
  if (name == "frames") return set(display_.frames);
  if (name == "teaching") {
    const bool was = teaching_on_;
    set(teaching_on_);
    if (teaching_on_ && !was) teaching_restart();
    return true;
  }
  if (model_->set_toggle(name, value)) {
    dirty_ = true;
    return true;
  }
  report_error("unknown toggle '" + name + "' for this scene");
  return false;
}

void Explorer::teaching_step() {
  TeachingStepper* stepper = model_->teaching();
  if (stepper == nullptr) {
    report_error("this scene has no Gauss-Newton iteration to step through");
    return;
  }
  teaching_on_ = true;
  try {
    stepper->step();
    teaching_error_.clear();
  } catch (const std::exception& e) {
    teaching_error_ = e.what();
  }
}

void Explorer::teaching_restart() {
  if (TeachingStepper* stepper = model_->teaching()) stepper->restart();
  teaching_error_.clear();
}

OutputRequests Explorer::take_output_requests() { return std::exchange(requests_, {}); }

std::vector<Handle> Explorer::all_handles() const { return model_->handles(); }

render::Camera Explorer::shown_camera(const ViewRect& view) const {
  render::Scene probe;
  probe.camera = camera_;
  return model_->for_view(std::move(probe), view.viewport()).camera;
}

void Explorer::frame(const std::vector<InputEvent>& events, const ViewRect& view) {
  if (model_->poll()) dirty_ = true;  // a refit finished between frames
  draw_panels(view);
  const ImGuiIO& io = ImGui::GetIO();
  for (const InputEvent& e : events) {
    switch (e.type) {
      case EventType::mouse_down:
      case EventType::mouse_up:
      case EventType::mouse_move:
      case EventType::scroll:
        mouse_x_ = e.x;
        mouse_y_ = e.y;
        handle_view_event(e, view);
        break;
      case EventType::key:
        if (!io.WantCaptureKeyboard || e.ctrl) handle_key(e);
        break;
      case EventType::text:
        break;  // ImGui's (text fields)
      case EventType::toggle:
        apply_toggle(e.name, e.value);
        break;
      case EventType::command:
        handle_command(e);
        break;
      case EventType::edit:
        try {
          const std::string note = model_->edit(e.path, e.data);
          if (!note.empty()) report_status(note);
          dirty_ = true;
        } catch (const std::exception& ex) {
          report_error(std::string("edit not applied: ") + ex.what());
        }
        break;
    }
  }
  if (dirty_) rebuild();
  draw_hover_label(view);
}

void Explorer::handle_view_event(const InputEvent& e, const ViewRect& view) {
  const ImGuiIO& io = ImGui::GetIO();
  const Eigen::Vector2d pixel(e.x - view.x, e.y - view.y);
  switch (e.type) {
    case EventType::mouse_down: {
      if (drag_ != Drag::none) return;
      // The view takes a press inside it that no ImGui window (a popup, say) is over.
      if (!view.contains(e.x, e.y) || ImGui::IsAnyItemActive() ||
          ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow)) {
        return;
      }
      drag_button_ = e.button;
      last_x_ = e.x;
      last_y_ = e.y;
      if (e.button == 0 && !e.shift) {
        const std::vector<Handle> handles = all_handles();
        if (const auto picked = pick_handle(handles, shown_camera(view), view.viewport(), pixel)) {
          drag_ = Drag::handle;
          drag_handle_ = handles[*picked].id;
          return;
        }
        drag_ = Drag::orbit;
      } else {
        drag_ = Drag::pan;
      }
      return;
    }
    case EventType::mouse_move: {
      const double dx = e.x - last_x_, dy = e.y - last_y_;
      last_x_ = e.x;
      last_y_ = e.y;
      if (drag_ == Drag::orbit) orbit(camera_, dx, dy);
      if (drag_ == Drag::pan) pan(camera_, dx, dy, view.height);
      if (drag_ == Drag::handle) {
        for (const Handle& h : all_handles()) {
          if (h.id != drag_handle_) continue;
          if (const auto to = drag_target(h, shown_camera(view), view.viewport(), pixel)) {
            model_->drag_handle(drag_handle_, *to);
            dirty_ = true;
          }
        }
      }
      return;
    }
    case EventType::mouse_up:
      if (drag_ != Drag::none && e.button == drag_button_) {
        drag_ = Drag::none;
        if (dirty_) rebuild();
      }
      return;
    case EventType::scroll:
      if (view.contains(e.x, e.y) && !io.WantCaptureMouse) zoom(camera_, e.dy);
      return;
    default:
      return;
  }
}

void Explorer::handle_key(const InputEvent& e) {
  const std::string& k = e.key;
  if (e.ctrl) {
    if (k == "s") save(save_path_);
    if (k == "q") quit_ = true;
    return;
  }
  if (k == "r") reset_view();
  else if (k == "t") apply_toggle("parallel_transport", std::nullopt);
  else if (k == "p") apply_toggle("tangent_planes", std::nullopt);
  else if (k == "f") apply_toggle("frames", std::nullopt);
  else if (k == "d") apply_toggle("data", std::nullopt);
  else if (k == "h") apply_toggle("heatmap", std::nullopt);
  else if (k == "n" || k == "space") teaching_step();
  else if (k == "b") teaching_restart();
  else if (k == "g") apply_toggle("teaching", std::nullopt);
  else if (k == "c") {
    camera_text_ = camera_json();
    ImGui::SetClipboardText(camera_text_.c_str());
    report_status("camera copied to the clipboard");
  } else if (k == "s") {
    requests_.view_screenshots.push_back(shot_path_);
  }
}

void Explorer::handle_command(const InputEvent& e) {
  const std::string& n = e.name;
  if (n == "open") {
    open(e.path);
  } else if (n == "save") {
    save(e.path.empty() ? std::string(save_path_) : e.path);
  } else if (n == "screenshot") {
    requests_.view_screenshots.push_back(e.path.empty() ? std::string(shot_path_) : e.path);
  } else if (n == "window_screenshot") {
    requests_.window_screenshots.push_back(e.path);
  } else if (n == "step") {
    teaching_step();
  } else if (n == "restart") {
    teaching_restart();
  } else if (n == "reset_view") {
    reset_view();
  } else if (n == "copy_camera") {
    camera_text_ = camera_json();
    ImGui::SetClipboardText(camera_text_.c_str());
  } else if (n == "quit") {
    quit_ = true;
  } else {
    report_error("unknown command '" + n + "'");
  }
}

render::Scene Explorer::scene_to_draw(const render::Viewport& view, bool decorations) const {
  render::Scene shown = apply_display_settings(built_, display_);
  shown.camera = camera_;
  render::Scene scene = model_->for_view(std::move(shown), view);
  if (teaching_on_) {
    if (const TeachingStepper* stepper = std::as_const(*model_).teaching()) {
      draw_teaching_steps(*stepper, scene);
    }
  }
  if (!decorations) return scene;
  // Handles: a ring around every draggable point, yellow while it is dragged.
  for (const Handle& h : all_handles()) {
    render::Marker ring;
    ring.position = h.position.cast<float>();
    ring.shape = render::MarkerShape::ring;
    ring.size = 16.0f;
    const bool active = drag_ == Drag::handle && drag_handle_ == h.id;
    ring.color = active ? render::rgba(1.0f, 0.85f, 0.1f) : render::rgba(0.15f, 0.15f, 0.15f, 0.9f);
    scene.markers.push_back(ring);
  }
  if (drag_label_) scene.labels.push_back(*drag_label_);
  return scene;
}

json::Value Explorer::state() const {
  json::Value s = json::Value::Object{};
  s.set("scene", model_->title());
  s.set("source", source_);
  s.set("numbers", numbers_);
  s.set("camera", json::parse(camera_json(), "camera"));
  s.set("error", error_);
  s.set("status", status_);
  json::Value teaching = json::Value::Object{};
  teaching.set("on", teaching_on_);
  if (const TeachingStepper* stepper = std::as_const(*model_).teaching()) {
    teaching.set("operation", stepper->operation());
    json::Value steps = json::Value::Array{};
    for (const TeachingStep& step : stepper->steps()) {
      json::Value st = json::Value::Object{};
      st.set("from", json::Value::Array{step.from.x(), step.from.y(), step.from.z()});
      st.set("delta", json::Value::Array{step.delta.x(), step.delta.y()});
      st.set("to", json::Value::Array{step.to.x(), step.to.y(), step.to.z()});
      st.set("norm", step.norm);
      steps.push_back(std::move(st));
    }
    teaching.set("steps", std::move(steps));
  }
  s.set("teaching", std::move(teaching));
  return s;
}

}  // namespace riemlab::gui
