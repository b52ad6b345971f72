// The explorer on a user's own demonstrations (`riemlab gui --data DEMOS.csv`, docs/gui.md,
// "Your data"): the panels of `riemlab show` (app/show/show_figure.hpp), one at a time, live.
// Change K and refit (EM on a thread of its own: fit_job.hpp; the window keeps drawing, the
// panel shows EM's progress), condition on a slider over the input (GMR at that input drawn in
// black, eqs. (19)-(25)), drag a task-parameterized model's new frames (their origins, ringed;
// the reproduction follows: Sec. III-D), and save the model (learn::write_model, never over an
// input).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenes/figures/figure.hpp"
#include "app/gui/fit_job.hpp"
#include "app/gui/scene_model.hpp"
#include "app/show/show_input.hpp"
#include "engine/io/output_file.hpp"

namespace riemlab::gui {

struct DataSources {
  std::string data;                        // --data DEMOS.csv
  std::optional<std::string> manifold;     // --manifold M
  std::optional<std::string> model;        // --model MODEL.json
  std::optional<std::string> frames;       // --frames FRAMES.json: the demonstrations' or a new situation's
  int components = 4;                      // --components K: the first fit's without --model
};

class DataModel final : public SceneModel {
 public:
  // Reads the files; without --model fits one at once (before the window opens). Throws the
  // readers' errors naming the file and the value, and DataError for files that do not fit
  // together (a model on another manifold than the data, frames for a GMM, ...).
  explicit DataModel(DataSources sources);

  std::string title() const override;
  render::Scene build() override;
  std::vector<Handle> handles() const override;
  void drag_handle(const std::string& id, const Eigen::Vector3d& to) override;
  bool set_toggle(std::string_view name, std::optional<bool> value) override;
  bool edit_parameters() override;  // data_panel.cpp
  json::Value numbers() const override;
  std::string edit(const std::string& path, const json::Value& value) override;
  render::Scene for_view(render::Scene scene, const render::Viewport& view) const override;
  json::Value to_json() const override;
  void save(const std::string& path) const override;
  std::string default_save_name() const override { return "model.json"; }
  bool opens_scene_files() const override { return false; }
  int view() const override { return view_; }
  bool poll() override;
  bool busy() const override { return job_ != nullptr; }
  void wait() override;
  std::unique_ptr<SceneModel> clone() const override { return std::make_unique<DataModel>(*this); }

  // Starts a refit with K components (1 to learn::kMaxComponents); false with a message if the
  // data cannot be refitted (a TP-GMM without its demonstrations' frames).
  bool refit(int k);
  const learn::Model& model() const { return input_.model; }

 private:
  void read(const DataSources& s);
  void fit_now();
  learn::FitOptions fit_options(int k) const;
  void take_fit();
  show::ShowInput shown() const;  // with the default reproduction
  std::vector<io::NamedFile> inputs() const;
  std::pair<double, double> input_range() const;
  bool can_refit() const;

  DataSources sources_;
  show::ShowInput input_;  // the model, the data, the frames; the reproduction is made in build()
  int k_ = 4;
  int asked_k_ = 0;          // the K slider's value (0: not yet shown)
  std::optional<double> t_;  // the slider's input, once set
  int view_ = 0;
  std::shared_ptr<FitJob> job_;
  std::string fit_note_;      // the last fit's summary, or why it failed
  figures::Figure figure_;
  std::vector<std::string> headings_;
};

}  // namespace riemlab::gui
