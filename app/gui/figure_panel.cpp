// The explorer's parameter panel of a figure (FigureModel::edit_parameters): the view, then per
// Gaussian its mean and ellipse, the other points, the conditioning lens' input and the scalars.
#include <imgui.h>

#include <algorithm>

#include "app/gui/difference_panel.hpp"
#include "app/gui/figure_model.hpp"

namespace riemlab::gui {

bool FigureModel::edit_point(const char* label, const std::string& path, Eigen::Vector3d& x) {
  float v[3] = {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z())};
  if (!ImGui::DragFloat3(label, v, 0.005f, -1.0f, 1.0f, "%.3f")) return false;
  const Eigen::Vector3d y(v[0], v[1], v[2]);
  if (y.norm() <= 1e-6) return false;  // (no direction: the point stays)
  x = y.normalized();
  moved(path);
  return true;
}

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
  const FigureFields f = fields();
  for (const FigureFields::Gaussian& g : f.gaussians) {
    ImGui::PushID(g.path.c_str());
    std::string name = g.path;
    if (name.rfind("parameters.", 0) == 0) name = name.substr(11);
    ImGui::TextUnformatted(name.c_str());
    changed |= edit_point("mean", g.mean_path(), *g.mean);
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
  for (const FigureFields::Point& p : f.points) {
    ImGui::PushID(p.path.c_str());
    std::string label = p.path;
    if (label.rfind("parameters.", 0) == 0) label = label.substr(11);
    changed |= edit_point(label.c_str(), p.path, *p.x);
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
  // A number goes through the file (edit): read again, its bounds are checked as a file's are.
  for (const FigureFields::Scalar& n : f.scalars) {
    double x = n.value;
    const std::string key = n.path.substr(n.path.rfind('.') + 1);
    if (ImGui::InputDouble(key.c_str(), &x, 0.0, 0.0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      edit(n.path, json::Value(x));  // (the fields are gone: read again by the next build)
      changed = true;
      break;
    }
  }
  return changed;
}

}  // namespace riemlab::gui
