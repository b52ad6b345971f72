// The explorer's parameter panel of a figure (FigureModel::edit_parameters): the view, then per
// Gaussian its mean and ellipse, the other points, the conditioning lens' input and the scalars.
#include <imgui.h>

#include <algorithm>

#include "app/gui/difference_panel.hpp"
#include "app/gui/figure_model.hpp"

namespace riemlab::gui {

bool FigureModel::edit_parameters() {
  bool changed = false;
  if (figure_->panels.size() > 1) {
    const std::vector<std::string> names = view_names();
    const char* shown = names[static_cast<std::size_t>(std::clamp(view_, 0, static_cast<int>(names.size()) - 1))].c_str();
    if (ImGui::BeginCombo(has_difference(*figure_) ? "heatmap (H)" : "panel", shown)) {
      for (int i = 0; i < static_cast<int>(names.size()); ++i) {
        if (ImGui::Selectable(names[static_cast<std::size_t>(i)].c_str(), i == view_)) {
          view_ = i;
          changed = true;
        }
      }
      ImGui::EndCombo();
    }
  }
  for (const GaussianSpec& g : parameters_.gaussians) {
    ImGui::PushID(g.mean.text().c_str());
    std::string name = g.mean.text();
    name = name.substr(0, name.size() - 5);  // without ".mean"
    if (name.rfind("parameters.", 0) == 0) name = name.substr(11);
    ImGui::TextUnformatted(name.c_str());
    Eigen::Vector3d mu = point_at(config_, g.mean);
    float m[3] = {static_cast<float>(mu.x()), static_cast<float>(mu.y()), static_cast<float>(mu.z())};
    if (ImGui::DragFloat3("mean", m, 0.005f, -1.0f, 1.0f, "%.3f")) {
      const Eigen::Vector3d x(m[0], m[1], m[2]);
      if (x.norm() > 1e-6) {
        set_point(config_, g.mean, x);
        changed = true;
      }
    }
    EllipseParameters e = ellipse(g);
    float s[2] = {static_cast<float>(e.sigma1), static_cast<float>(e.sigma2)};
    float angle = static_cast<float>(e.angle_deg);
    bool edited = ImGui::DragFloat2("sigma 1, 2", s, 0.002f, 0.0f, 3.0f, "%.3f");
    edited |= ImGui::DragFloat("angle (deg)", &angle, 0.5f, -180.0f, 180.0f, "%.1f");
    if (edited) {
      e.sigma1 = s[0];
      e.sigma2 = s[1];
      e.angle_deg = angle;
      set_ellipse(g, e);
      changed = true;
    }
    ImGui::PopID();
  }
  for (const JsonPath& p : parameters_.points) {
    ImGui::PushID(p.text().c_str());
    Eigen::Vector3d x = point_at(config_, p);
    float v[3] = {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z())};
    std::string label = p.text();
    if (label.rfind("parameters.", 0) == 0) label = label.substr(11);
    if (ImGui::DragFloat3(label.c_str(), v, 0.005f, -1.0f, 1.0f, "%.3f")) {
      const Eigen::Vector3d y(v[0], v[1], v[2]);
      if (y.norm() > 1e-6) {
        set_point(config_, p, y);
        changed = true;
      }
    }
    ImGui::PopID();
  }
  if (lens_) {
    float t = static_cast<float>(lens_->t());
    if (ImGui::SliderFloat("input t", &t, static_cast<float>(lens_->t_min()),
                           static_cast<float>(lens_->t_max()), "%.2f")) {
      lens_t_ = t;
      changed = true;
    }
  }
  for (const JsonPath& p : parameters_.scalars) {
    double x = value_at(config_, p).as_number();
    const std::string& key = std::get<std::string>(p.steps.back());
    if (ImGui::InputDouble(key.c_str(), &x, 0.0, 0.0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      value_at(config_, p) = x;
      changed = true;
    }
  }
  return changed;
}

}  // namespace riemlab::gui
