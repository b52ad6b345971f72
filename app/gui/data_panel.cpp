// The data mode's widgets in the explorer's Parameters section (data_model.hpp): the panel shown,
// K and Refit with EM's progress, the input slider, the new frames.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/data_model.hpp"
#include "app/show/show_figure.hpp"

namespace riemlab::gui {
namespace {

const ImVec4 kDim(0.4f, 0.4f, 0.45f, 1.0f);

}  // namespace

bool DataModel::edit_parameters() {
  bool changed = false;
  if (!headings_.empty()) {
    const std::string current = headings_[static_cast<std::size_t>(view_)];
    if (ImGui::BeginCombo("panel", current.c_str())) {
      for (std::size_t i = 0; i < headings_.size(); ++i)
        if (ImGui::Selectable(headings_[i].c_str(), static_cast<int>(i) == view_)) {
          view_ = static_cast<int>(i);
          changed = true;
        }
      ImGui::EndCombo();
    }
  }
  if (asked_k_ == 0) asked_k_ = k_;
  ImGui::SliderInt("K", &asked_k_, 1, std::max(12, k_));
  ImGui::SameLine();
  if (busy()) {
    ImGui::TextColored(kDim, "fitting");
    const FitJob::Progress p = job_->progress();
    char text[96];
    std::snprintf(text, sizeof text, "K = %d, EM step %d: %.4g", p.k, p.step, p.average_log_likelihood);
    ImGui::ProgressBar(p.max_steps > 0 ? static_cast<float>(p.step) / static_cast<float>(p.max_steps) : 0.0f,
                       ImVec2(-1.0f, 0.0f), text);
  } else if (ImGui::Button("Refit")) {
    refit(asked_k_);
  }
  if (!fit_note_.empty()) ImGui::TextWrapped("%s", fit_note_.c_str());
  if (t_) {
    const auto [low, high] = input_range();
    float t = static_cast<float>(*t_);
    if (ImGui::SliderFloat("input", &t, static_cast<float>(low), static_cast<float>(high), "%.3f")) {
      t_ = static_cast<double>(t);
      changed = true;
    }
    ImGui::TextColored(kDim, "GMR at this input is drawn in black");
  }
  if (!input_.frames.empty() && input_.model.task_parameterized)
    ImGui::TextColored(kDim, "drag a ringed frame origin (sphere, orientation panels)");
  return changed;
}

}  // namespace riemlab::gui
