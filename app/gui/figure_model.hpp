// A figure of the paper as an explorable scene: its scene file (assets/figures/NAME.json) is the
// state; every edit (a dragged mean, a covariance, a switch) changes that file's parameters, and
// the figure's own builder (scenes/figures/) rebuilds the panels from them. One panel is shown at a
// time; for Fig. 3 the difference of its two heatmaps is a third view (difference_panel.hpp).
// What can be edited is found in the parameters by shape (figure_parameters.hpp); the panel's
// widgets are in figure_panel.cpp.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenes/figures/figures.hpp"
#include "app/gui/conditioning_lens.hpp"
#include "app/gui/covariance_2d.hpp"
#include "app/gui/figure_parameters.hpp"
#include "app/gui/scene_model.hpp"

namespace riemlab::gui {

class FigureModel final : public SceneModel {
 public:
  // `config` is the parsed scene file, `entry` the figure it names.
  FigureModel(json::Value config, const figures::FigureEntry& entry);

  std::string title() const override;
  render::Scene build() override;
  std::vector<Handle> handles() const override;
  void drag_handle(const std::string& id, const Eigen::Vector3d& to) override;
  std::vector<Toggle> toggles() const override;
  bool set_toggle(std::string_view name, std::optional<bool> value) override;
  bool edit_parameters() override;  // figure_panel.cpp
  json::Value numbers() const override;
  std::string edit(const std::string& path, const json::Value& value) override;
  render::Scene for_view(render::Scene scene, const render::Viewport& view) const override;
  json::Value to_json() const override { return config_; }
  TeachingStepper* teaching() override { return teaching_ ? &*teaching_ : nullptr; }
  std::unique_ptr<SceneModel> clone() const override {
    return std::make_unique<FigureModel>(*this);
  }

  // The views offered: the panels by title, then "difference" if available.
  std::vector<std::string> view_names() const;
  int view() const { return view_; }

 private:
  EllipseParameters& ellipse(const GaussianSpec& g);
  std::string set_ellipse(const GaussianSpec& g, EllipseParameters e);
  double ellipse_sigma_scale() const;

  json::Value config_;
  const figures::FigureEntry* entry_;
  FigureParameters parameters_;
  std::map<std::string, EllipseParameters> ellipses_;  // by covariance path
  // The built figure, shared (not copied) by clones: the explorer keeps a clone of the last
  // model that built, and a figure with its panels is large.
  std::shared_ptr<const figures::Figure> figure_ = std::make_shared<const figures::Figure>();
  int view_ = 0;
  std::optional<int> framed_view_;  // the panel whose framing figure_ holds
  std::optional<TeachingStepper> teaching_;
  // Conditioning scenes (Fig. 9): the explorer's curve with transport on or off, and input t.
  std::optional<ConditioningLens> lens_;
  bool lens_transport_ = true;
  std::optional<double> lens_t_;
};

}  // namespace riemlab::gui
