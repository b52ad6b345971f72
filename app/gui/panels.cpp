// The explorer's side panel (Dear ImGui): scene files, parameters, display, live numbers,
// teaching mode and view. Every button has a key or a replayable command (docs/gui.md).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "app/gui/explorer.hpp"
#include "app/gui/scene_registry.hpp"

namespace riemlab::gui {
namespace {

const ImVec4 kErrorColor(0.85f, 0.1f, 0.1f, 1.0f);
const ImVec4 kOkColor(0.1f, 0.5f, 0.15f, 1.0f);
const ImVec4 kDimColor(0.4f, 0.4f, 0.45f, 1.0f);

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", v);
  return buffer;
}

bool all_numbers(const json::Value& v) {
  if (!v.is_array()) return false;
  for (const json::Value& e : v.as_array()) {
    if (!e.is_number()) return false;
  }
  return true;
}

std::string inline_text(const json::Value& v) {
  switch (v.type()) {
    case json::Value::Type::Null: return "-";
    case json::Value::Type::Bool: return v.as_bool() ? "yes" : "no";
    case json::Value::Type::Number: return number_text(v.as_number());
    case json::Value::Type::String: return v.as_string();
    case json::Value::Type::Array: {
      std::string s = "(";
      for (std::size_t i = 0; i < v.size(); ++i) {
        s += (i ? ", " : "") + (v.at(i).is_array() ? inline_text(v.at(i)) : number_text(v.at(i).as_number()));
      }
      return s + ")";
    }
    case json::Value::Type::Object: return "{...}";
  }
  return "";
}

bool is_matrix(const json::Value& v) {
  if (!v.is_array() || v.size() == 0) return false;
  for (const json::Value& row : v.as_array()) {
    if (!all_numbers(row)) return false;
  }
  return true;
}

// A JSON value as a tree: objects open as nodes, vectors and matrices inline.
void show_value(const std::string& name, const json::Value& v) {
  if (v.is_object()) {
    if (ImGui::TreeNodeEx(name.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      for (const auto& [key, member] : v.as_object()) show_value(key, member);
      ImGui::TreePop();
    }
    return;
  }
  if (v.is_array() && !all_numbers(v) && !is_matrix(v)) {
    if (ImGui::TreeNodeEx(name.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      for (std::size_t i = 0; i < v.size(); ++i) show_value(name + "[" + std::to_string(i) + "]", v.at(i));
      ImGui::TreePop();
    }
    return;
  }
  if (v.is_bool() && (name == "converged")) {
    ImGui::TextColored(v.as_bool() ? kOkColor : kErrorColor, "%s: %s", name.c_str(),
                       v.as_bool() ? "yes" : "NO");
    return;
  }
  ImGui::TextWrapped("%s: %s", name.c_str(), inline_text(v).c_str());
}

void copy_into(char* buffer, std::size_t size, const std::string& text) {
  std::snprintf(buffer, size, "%s", text.c_str());
}

}  // namespace

void Explorer::draw_panels(const ViewRect& view) {
  const ImGuiIO& io = ImGui::GetIO();
  // The panel fills the window right of the view.
  const float left = static_cast<float>(view.x + view.width);
  ImGui::SetNextWindowPos(ImVec2(left, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - left, io.DisplaySize.y));
  ImGui::Begin("riemlab explorer", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  const auto wrapped = [](const ImVec4& color, const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
  };
  ImGui::TextWrapped("%s", model_->title().c_str());
  wrapped(kDimColor, source_);
  if (!error_.empty()) wrapped(kErrorColor, error_);
  if (!status_.empty()) wrapped(kOkColor, status_);
  ImGui::Separator();
  draw_scene_section();
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushItemWidth(-110.0f);
    if (model_->edit_parameters()) dirty_ = true;
    ImGui::PopItemWidth();
  }
  draw_display_section();
  draw_numbers_section();
  draw_teaching_section();
  if (ImGui::CollapsingHeader("View")) {
    if (ImGui::Button("Reset view (R)")) reset_view();
    ImGui::SameLine();
    if (ImGui::Button("Copy camera (C)")) {
      camera_text_ = camera_json();
      ImGui::SetClipboardText(camera_text_.c_str());
      report_status("camera copied to the clipboard");
    }
    if (!camera_text_.empty()) {
      ImGui::InputTextMultiline("##camera", camera_text_.data(), camera_text_.size() + 1,
                                ImVec2(-1.0f, ImGui::GetTextLineHeight() * 6),
                                ImGuiInputTextFlags_ReadOnly);
    }
    ImGui::InputText("##shot", shot_path_, sizeof shot_path_);
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (S)")) requests_.view_screenshots.push_back(shot_path_);
  }
  ImGui::Separator();
  ImGui::TextColored(kDimColor,
                     "drag: orbit / move a point   right drag: pan\n"
                     "wheel: zoom   R: reset view   T: transport\n"
                     "G: teaching   N: step   B: restart   Ctrl+S: save");
  ImGui::End();
}

void Explorer::draw_scene_section() {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (open_path_[0] == '\0') copy_into(open_path_, sizeof open_path_, source_);
  if (save_path_[0] == '\0') copy_into(save_path_, sizeof save_path_, model_->default_save_name());
  if (shot_path_[0] == '\0') copy_into(shot_path_, sizeof shot_path_, "screenshot.png");
  if (!model_->opens_scene_files()) {
    ImGui::PushItemWidth(-70.0f);
    ImGui::InputText("##save", save_path_, sizeof save_path_);
    ImGui::SameLine();
    if (ImGui::Button("Save")) save(save_path_);
    ImGui::PopItemWidth();
    return;
  }
  const std::vector<std::filesystem::path> files = known_scene_files();
  if (!files.empty() &&
      ImGui::BeginCombo("figure", std::filesystem::path(source_).filename().string().c_str())) {
    for (const std::filesystem::path& f : files) {
      if (ImGui::Selectable(f.filename().string().c_str(), f.string() == source_)) {
        if (open(f.string())) copy_into(open_path_, sizeof open_path_, f.string());
      }
    }
    ImGui::EndCombo();
  }
  ImGui::PushItemWidth(-70.0f);
  ImGui::InputText("##open", open_path_, sizeof open_path_);
  ImGui::SameLine();
  if (ImGui::Button("Open")) open(open_path_);
  ImGui::InputText("##save", save_path_, sizeof save_path_);
  ImGui::SameLine();
  if (ImGui::Button("Save")) save(save_path_);
  ImGui::PopItemWidth();
}

void Explorer::draw_display_section() {
  if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (Toggle t : model_->toggles()) {
    if (ImGui::Checkbox(t.label.c_str(), &t.value)) apply_toggle(t.name, t.value);
  }
  ImGui::Checkbox("tangent planes (P)", &display_.tangent_planes);
  ImGui::SameLine();
  ImGui::Checkbox("frames (F)", &display_.frames);
  if (!built_.sphere.heatmap) return;
  const render::Heatmap& heatmap = *built_.sphere.heatmap;
  const char* maps[] = {"scene's own", "paper (blue-red)", "viridis"};
  int map = !display_.colormap ? 0 : (*display_.colormap == render::Colormap::paper ? 1 : 2);
  ImGui::PushItemWidth(-110.0f);
  if (ImGui::Combo("colormap", &map, maps, 3)) {
    if (map == 0) display_.colormap.reset();
    else display_.colormap = map == 1 ? render::Colormap::paper : render::Colormap::viridis;
  }
  if (ImGui::Checkbox("automatic range", &display_.auto_range) && !display_.auto_range) {
    display_.low = heatmap.low;
    display_.high = heatmap.high;
  }
  if (!display_.auto_range) {
    float range[2] = {display_.low, display_.high};
    if (ImGui::DragFloat2("low, high", range, 0.05f)) {
      display_.low = range[0];
      display_.high = std::max(range[1], range[0] + 1e-3f);
    }
  } else {
    ImGui::TextColored(kDimColor, "range [%.3g, %.3g]", heatmap.low, heatmap.high);
  }
  ImGui::SliderInt("contours", &display_.contour_levels, 0, 20);
  ImGui::PopItemWidth();
}

void Explorer::draw_numbers_section() {
  if (!ImGui::CollapsingHeader("Live numbers", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (numbers_.is_object()) {
    for (const auto& [key, value] : numbers_.as_object()) show_value(key, value);
  }
}

void Explorer::draw_teaching_section() {
  TeachingStepper* stepper = model_->teaching();
  if (stepper == nullptr) return;
  if (!ImGui::CollapsingHeader("Teaching mode", teaching_on_ ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  ImGui::TextWrapped("Gauss-Newton for the %s, one iteration at a time: Delta (orange) on the "
                     "tangent plane at the estimate, then mu <- Exp_mu(Delta).",
                     stepper->operation().c_str());
  bool on = teaching_on_;
  if (ImGui::Checkbox("show steps (G)", &on)) apply_toggle("teaching", on);
  ImGui::SameLine();
  if (ImGui::Button("Step (N)")) teaching_step();
  ImGui::SameLine();
  if (ImGui::Button("Restart (B)")) teaching_restart();
  const std::vector<TeachingStep>& steps = stepper->steps();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    ImGui::Text("%2zu  |Delta| = %.3e", i + 1, steps[i].norm);
  }
  if (stepper->converged()) ImGui::TextColored(kOkColor, "converged (|Delta| < 1e-10)");
  if (!teaching_error_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", teaching_error_.c_str());
    ImGui::PopStyleColor();
  }
}

std::optional<Explorer::HandleLabel> Explorer::handle_label(const ViewRect& view) const {
  if (!view.contains(mouse_x_, mouse_y_)) return std::nullopt;
  const Eigen::Vector2d pixel(mouse_x_ - view.x, mouse_y_ - view.y);
  const std::vector<Handle> handles = all_handles();
  std::optional<std::size_t> picked;
  if (drag_ == Drag::handle) {
    for (std::size_t i = 0; i < handles.size(); ++i) {
      if (handles[i].id == drag_handle_) picked = i;
    }
  } else if (drag_ == Drag::none) {
    picked = pick_handle(handles, shown_camera(view), view.viewport(), pixel);
  }
  if (!picked) return std::nullopt;
  const Handle& h = handles[*picked];
  char text[160];
  std::snprintf(text, sizeof text, "%s (%.3f, %.3f, %.3f)", h.label.c_str(), h.position.x(),
                h.position.y(), h.position.z());
  return HandleLabel{text, static_cast<float>(mouse_x_) + 14.0f, static_cast<float>(mouse_y_) + 10.0f};
}

void Explorer::draw_hover_label(const ViewRect& view) {
  drag_label_.reset();
  const std::optional<HandleLabel> label = handle_label(view);
  if (!label) return;
  if (drag_ == Drag::handle) {
    // The dragged handle's label is drawn by the view, which a drag redraws anyway; drawn by
    // ImGui over the view it would make the panel's layer unusable (window_layers.hpp).
    render::Label l;
    l.text = label->text;
    l.pixel = Eigen::Vector2f(label->x - static_cast<float>(view.x), label->y - static_cast<float>(view.y));
    l.offset = Eigen::Vector2f::Zero();
    l.size = 16.0f;
    l.color = render::rgba(0.08f, 0.08f, 0.08f);
    l.halo = render::rgba(1.0f, 1.0f, 0.94f, 0.95f);
    drag_label_ = std::move(l);
    return;
  }
  ImDrawList* list = ImGui::GetForegroundDrawList();
  const ImVec2 at(label->x, label->y);
  const ImVec2 size = ImGui::CalcTextSize(label->text.c_str());
  list->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                      IM_COL32(255, 255, 240, 230), 3.0f);
  list->AddText(at, IM_COL32(20, 20, 20, 255), label->text.c_str());
}

}  // namespace riemlab::gui
