// A figure of the paper as an explorable scene: its scene file (assets/figures/NAME.json) is the
// state; every edit (a dragged mean, a covariance, a switch) changes that file's parameters, and
// the figure's own builder (scenes/figures/) rebuilds the panels from them. One panel is shown at a
// time; for a figure whose first two panels are heatmaps (Fig. 3: the true log-likelihood and its
// approximation) their difference is offered as a third view.
//
// What can be dragged is found in the parameters by shape: every {"mean": [x, y, z],
// "covariance": 2 x 2} is a Gaussian on S^2 (its mean, and the two axes of its ellipse on the
// tangent plane), and 3-vectors named initial, g, h, b, point or starts[i] are points of S^2.
// Booleans are switches (parallel_transport, ...), plain numbers are editable.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenes/figures/figures.hpp"
#include "app/gui/conditioning_lens.hpp"
#include "app/gui/covariance_2d.hpp"
#include "app/gui/json_path.hpp"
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
  bool edit_parameters() override;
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
  struct GaussianSpec {
    JsonPath mean, covariance;
  };
  void discover();  // finds Gaussians, points, switches and numbers in the parameters
  Eigen::Vector3d point_at(const JsonPath& path) const;
  void set_point(const JsonPath& path, const Eigen::Vector3d& x);
  EllipseParameters& ellipse(const GaussianSpec& g);
  std::string set_ellipse(const GaussianSpec& g, EllipseParameters e);
  double ellipse_sigma_scale() const;
  bool has_difference() const;
  render::Scene difference_panel() const;
  void make_teaching();

  json::Value config_;
  const figures::FigureEntry* entry_;
  std::vector<GaussianSpec> gaussians_;
  std::vector<JsonPath> points_;    // other points of S^2
  std::vector<JsonPath> switches_;  // booleans
  std::vector<JsonPath> scalars_;   // plain numbers directly under "parameters"
  std::map<std::string, EllipseParameters> ellipses_;  // by covariance path
  figures::Figure figure_;
  int view_ = 0;
  std::optional<TeachingStepper> teaching_;
  // Conditioning scenes (Fig. 9): the explorer's curve with transport on or off, and input t.
  std::optional<ConditioningLens> lens_;
  bool lens_transport_ = true;
  std::optional<double> lens_t_;
};

}  // namespace riemlab::gui
