// A figure of the paper as an explorable scene. Its scene file (assets/figures/NAME.json) is read
// once into the figure's typed parameters (scenes/figures/figure_parameters.hpp), which are the
// state: a dragged mean, an ellipse or a switch changes one of their fields, and the figure is
// rebuilt from them without reading JSON. The file is written back only by to_json() (Save). An
// edit given as JSON (a replayed `edit` event, a number typed in the panel) goes into the file,
// which is read again, so that it is checked as a file is. One panel is shown at a time; for
// Fig. 3 the difference of its two heatmaps is a third view (difference_panel.hpp). The panel's
// widgets are in figure_panel.cpp.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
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
  json::Value to_json() const override;
  TeachingStepper* teaching() override { return teaching_ ? &*teaching_ : nullptr; }
  std::unique_ptr<SceneModel> clone() const override {
    return std::make_unique<FigureModel>(*this);
  }
  FigureModel(const FigureModel& other);
  FigureModel& operator=(const FigureModel&) = delete;

  // The views offered: the panels by title, then "difference" if available.
  std::vector<std::string> view_names() const;
  int view() const { return view_; }

 private:
  // What the parameters declare (none before the first build and after an edit given as JSON).
  FigureFields fields() const { return parameters_ ? fields_of(*parameters_) : FigureFields{}; }
  EllipseParameters ellipse(const FigureFields::Gaussian& g) const;
  std::string set_ellipse(const FigureFields::Gaussian& g, EllipseParameters e);
  // parameters.ellipse_sigma: the handles sit at the ends of the ellipses as drawn.
  static double ellipse_sigma_scale(const FigureFields& f);
  void moved(const std::string& path) { moved_.insert(path); }
  // A point's three coordinates as an ImGui widget (figure_panel.cpp); true if changed.
  bool edit_point(const char* label, const std::string& path, Eigen::Vector3d& x);
  // The scene file with the fields changed in place written into it.
  json::Value written() const;

  json::Value config_;  // the scene file as opened, with the edits given as JSON
  const figures::FigureEntry* entry_;
  // The typed parameters, read from config_ by build() (again after an edit given as JSON).
  std::unique_ptr<figures::FigureParameters> parameters_;
  std::set<std::string> moved_;  // paths of the fields changed in place since they were read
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
