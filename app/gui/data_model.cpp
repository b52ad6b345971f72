// The explorer's data mode (data_model.hpp): reading, fitting and refitting, the live figure,
// handles, edits and saving. Its ImGui widgets are in data_panel.cpp.
#include "app/gui/data_model.hpp"

#include <algorithm>
#include <filesystem>

#include "scenes/figures/figure_renderer.hpp"
#include "app/show/show_figure.hpp"
#include "app/show/show_layout.hpp"
#include "engine/errors.hpp"
#include "engine/io/output_file.hpp"
#include "engine/learn/frames_file.hpp"

namespace riemlab::gui {
namespace {

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// A figure's heading ("factor 1: ℝ³ (x, y, z)") in the letters of the explorer's ImGui font,
// which has no ℝ nor most superscripts: "factor 1: R3 (x, y, z)".
std::string imgui_heading(std::string heading) {
  static const char* const kSuperscripts[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  const auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = heading.find(from); at != std::string::npos; at = heading.find(from, at + to.size()))
      heading.replace(at, from.size(), to);
  };
  replace_all("ℝ", "R");
  for (char d = '0'; d <= '9'; ++d) replace_all(kSuperscripts[d - '0'], std::string(1, d));
  return heading;
}

}  // namespace

DataModel::DataModel(DataSources sources) : sources_(std::move(sources)), k_(sources_.components) {
  read(sources_);
  if (!sources_.model) fit_now();
  k_ = static_cast<int>(input_.model.gmm().size());
  const auto [low, high] = input_range();
  if (show::axis_factor(input_) >= 0) t_ = 0.5 * (low + high);
}

void DataModel::read(const DataSources& s) {
  std::optional<Manifold> m;
  if (s.manifold) m = Manifold::parse(*s.manifold);
  input_.data = learn::read_demonstrations_csv(s.data, m);
  const Manifold& dm = input_.data->manifold;
  if (s.model) {
    input_.model = learn::read_model(*s.model);
    input_.model_source = *s.model;
    if (!(input_.model.manifold() == dm))
      throw DataError("the model " + *s.model + " is on " + input_.model.manifold().key() + ", the data " + s.data +
                      " on " + dm.key() + ": they must be on the same manifold");
  }
  if (s.frames) {
    const json::Value v = json::parse_file(*s.frames);
    if (v.is_object() && v.contains("demonstrations")) input_.demonstration_frames = learn::read_demonstration_frames(*s.frames, *input_.data);
    else input_.frames = learn::read_frames(*s.frames, dm);
    if (s.model && !input_.model.task_parameterized)
      throw DataError(*s.frames + ": frames are for a task-parameterized model; " + *s.model + " is a GMM");
    if (!s.model && input_.demonstration_frames.empty())
      throw DataError(*s.frames + " gives a new situation's frames; fitting a TP-GMM needs the demonstrations' "
                      "(as riemlab fit --frames takes them), or give the model (--model)");
  }
  if (input_.frames.empty() && !input_.demonstration_frames.empty()) input_.frames = input_.demonstration_frames.front();
  if (s.model && input_.model.task_parameterized && !input_.frames.empty() &&
      input_.frames.size() != input_.model.frames.size())
    throw DataError(*s.frames + ": " + std::to_string(input_.frames.size()) + " frames, but the model " + *s.model +
                    " has " + std::to_string(input_.model.frames.size()));
}

learn::FitOptions DataModel::fit_options(int k) const {
  learn::FitOptions o;
  o.k_min = o.k_max = k;
  const Manifold& m = input_.data->manifold;
  o.init = m.factor_count() > 1 && m.factor(0).name() == "R1" ? learn::Init::Time : learn::Init::KMeans;
  o.em.regularization = input_.model.info.regularization.value_or(Regularization::shrinkage(1e-3));
  return o;
}

void DataModel::fit_now() {
  job_ = std::make_shared<FitJob>(*input_.data, input_.demonstration_frames, fit_options(k_));
  take_fit();
  if (input_.model.frames.empty()) throw DataError(fit_note_);
}

bool DataModel::can_refit() const {
  return !input_.model.task_parameterized || !input_.demonstration_frames.empty();
}

bool DataModel::refit(int k) {
  if (!can_refit()) {
    fit_note_ = "cannot refit: a task-parameterized model needs its demonstrations' frames (--frames)";
    return false;
  }
  const long long samples = input_.data->samples();
  if (k < 1 || k > learn::kMaxComponents || k > samples) {
    fit_note_ = "cannot refit with K = " + std::to_string(k) + ": K must be in [1, " +
                std::to_string(std::min<long long>(learn::kMaxComponents, samples)) + "]";
    return false;
  }
  job_.reset();  // a refit still running is stopped
  k_ = k;
  job_ = std::make_shared<FitJob>(*input_.data, input_.demonstration_frames, fit_options(k));
  fit_note_.clear();
  return true;
}

void DataModel::take_fit() {
  const std::shared_ptr<FitJob> job = std::exchange(job_, nullptr);
  try {
    const std::vector<learn::FitResult> fits = job->take();
    learn::Model model{{}, !input_.demonstration_frames.empty(), {}};
    for (const learn::FitResult& f : fits) {
      model.frames.push_back(f.gmm);
      if (model.task_parameterized) model.info.frame_em.push_back(f.report);
    }
    learn::ModelInfo& info = model.info;
    info.em = fits.front().report;
    info.init = fit_options(k_).init == learn::Init::Time ? "time" : "kmeans++";
    info.regularization = fit_options(k_).em.regularization;
    for (const learn::KScore& s : fits.front().scores) info.bic.emplace_back(s.k, s.bic);
    info.data_file = input_.data->source;
    info.demonstrations = static_cast<int>(input_.data->demos.size());
    info.samples = input_.data->samples();
    info.sign_flips = input_.data->sign_flips;
    info.command = "riemlab gui --data " + input_.data->source + " (refit with K = " + std::to_string(k_) + ")";
    input_.model = std::move(model);
    if (input_.model_source.empty()) input_.model_source = "fitted to " + file_name(input_.data->source);
    fit_note_ = "fitted K = " + std::to_string(k_) + ": " + fits.front().report.to_string();
  } catch (const std::exception& e) {
    fit_note_ = std::string("the refit failed: ") + e.what() + " (the model is kept)";
  }
}

bool DataModel::poll() {
  if (!job_ || !job_->done()) return false;
  take_fit();
  return true;
}

void DataModel::wait() {
  if (job_) job_->wait();
}

std::pair<double, double> DataModel::input_range() const {
  const int axis = show::axis_factor(input_);
  return axis >= 0 ? show::input_range(input_, axis) : std::pair{0.0, 1.0};
}

show::ShowInput DataModel::shown() const { return show::with_reproduction(input_, 100); }

std::string DataModel::title() const {
  const learn::Model& m = input_.model;
  return "Your data: " + file_name(input_.data->source) + ", " + (m.task_parameterized ? "a TP-GMM" : "a GMM") +
         " (K = " + std::to_string(m.gmm().size()) + ") on " + m.manifold().key();
}

render::Scene DataModel::build() {
  show::ShowOptions options;
  options.name = "data";
  options.condition_at = t_;
  figure_ = show::build_show_figure(shown(), options);
  headings_.clear();
  for (const json::Value& p : figure_.numbers["panels"].as_array()) headings_.push_back(imgui_heading(p["heading"].string()));
  view_ = std::clamp(view_, 0, static_cast<int>(figure_.panels.size()) - 1);
  return figure_.panels[static_cast<std::size_t>(view_)];
}

render::Scene DataModel::for_view(render::Scene scene, const render::Viewport& view) const {
  // One panel at the view's height, whole in its width (figures::fitted_for).
  return figures::fitted_for(scene, view, view.height, figure_.design_height / figures::grid_rows(figure_),
                             figures::panel_aspect(figure_));
}

}  // namespace riemlab::gui
