// The explorer's data mode (data_model.hpp): what the mouse drags (the new frames' origins),
// replayed edits, the live numbers, and saving the model.
#include <algorithm>
#include <cmath>

#include "scenes/figures/numbers_json.hpp"
#include "app/gui/data_model.hpp"
#include "app/show/show_figure.hpp"
#include "app/show/show_layout.hpp"
#include "engine/errors.hpp"
#include "engine/io/output_file.hpp"

namespace riemlab::gui {
namespace {

// "frames[1]" (optionally followed by ".b") -> 1, or nothing.
std::optional<std::size_t> frame_index(std::string_view id) {
  if (id.ends_with(".b")) id.remove_suffix(2);
  if (!id.starts_with("frames[") || !id.ends_with("]")) return std::nullopt;
  const std::string digits(id.substr(7, id.size() - 8));
  if (digits.empty() || digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return static_cast<std::size_t>(std::stoi(digits));
}

// Where a frame's origin is grabbed in panel `plan`: the point offset of its S^2 factor, or of
// the R^3 factor placing an S^3 panel's frames; -1 where it is not drawn.
int grabbed_offset(const Manifold& m, const show::PanelPlan& plan) {
  if (plan.kind == show::PanelKind::sphere) return m.point_offset(plan.factor);
  if (plan.kind == show::PanelKind::orientation && plan.position_factor >= 0) return m.point_offset(plan.position_factor);
  return -1;
}

}  // namespace

std::vector<Handle> DataModel::handles() const {
  std::vector<Handle> out;
  if (!input_.model.task_parameterized || input_.frames.empty()) return out;
  const Manifold& m = input_.model.manifold();
  const show::PanelPlan plan = show::plan_layout(m, show::axis_factor(shown())).panels.at(static_cast<std::size_t>(view_));
  const int at = grabbed_offset(m, plan);
  if (at < 0) return out;
  for (std::size_t j = 0; j < input_.frames.size(); ++j) {
    Handle h{"frames[" + std::to_string(j) + "]", input_.frames[j].b().segment<3>(at), "frame " + std::to_string(j + 1),
             std::nullopt};
    h.in_view_plane = plan.kind == show::PanelKind::orientation;
    out.push_back(std::move(h));
  }
  return out;
}

void DataModel::drag_handle(const std::string& id, const Eigen::Vector3d& to) {
  const std::optional<std::size_t> j = frame_index(id);
  if (!j || *j >= input_.frames.size() || !to.allFinite()) return;
  const Manifold& m = input_.model.manifold();
  const show::PanelPlan plan = show::plan_layout(m, show::axis_factor(shown())).panels.at(static_cast<std::size_t>(view_));
  const int at = grabbed_offset(m, plan);
  if (at < 0) return;
  Eigen::VectorXd b = input_.frames[*j].b();
  b.segment<3>(at) = plan.kind == show::PanelKind::sphere ? Eigen::Vector3d(to.normalized()) : to;
  input_.frames[*j] = TaskParameters<Manifold>(m, input_.frames[*j].a(), b);
}

bool DataModel::set_toggle(std::string_view name, std::optional<bool> value) {
  (void)value;
  if (!name.starts_with("panel=")) return false;
  const std::string digits(name.substr(6));
  if (digits.empty() || digits.size() > 2 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  view_ = std::stoi(digits);
  return true;
}

std::string DataModel::edit(const std::string& path, const json::Value& value) {
  if (path == "components") {
    if (!refit(value.integer())) throw json::TypeError("components: " + fit_note_);
    return "refitting with K = " + std::to_string(k_);
  }
  if (path == "condition_at") {
    const auto [low, high] = input_range();
    if (show::axis_factor(input_) < 0) throw json::TypeError("condition_at: this model has no R1 input to condition on");
    t_ = std::clamp(value.number(), low, high);
    return t_ == value.number() ? std::string() : "condition_at clamped to the data's range";
  }
  if (path == "panel") {
    view_ = std::clamp(value.integer(), 0, static_cast<int>(headings_.size()) - 1);
    return "";
  }
  if (const std::optional<std::size_t> j = frame_index(path); j && path.ends_with(".b")) {
    if (*j >= input_.frames.size()) throw json::TypeError(path + ": there are " + std::to_string(input_.frames.size()) + " new frames");
    const Manifold& m = input_.model.manifold();
    const std::vector<double> b = value.numbers(static_cast<std::size_t>(m.ambient_dim()));
    input_.frames[*j] = TaskParameters<Manifold>(m, input_.frames[*j].a(), Eigen::Map<const Eigen::VectorXd>(b.data(), m.ambient_dim()));
    return "";
  }
  throw json::TypeError("the data mode has no parameter '" + path + "' (components, condition_at, panel, frames[j].b)");
}

std::vector<io::NamedFile> DataModel::inputs() const {
  std::vector<io::NamedFile> files{{sources_.data, "the demonstrations (--data)"}};
  if (sources_.model) files.push_back({*sources_.model, "the model (--model)"});
  if (sources_.frames) files.push_back({*sources_.frames, "the frames (--frames)"});
  return files;
}

void DataModel::save(const std::string& path) const {
  io::check_outputs({{path, "the model file"}}, inputs());
  learn::write_model(path, input_.model);
}

json::Value DataModel::to_json() const { return learn::to_json(input_.model); }

json::Value DataModel::numbers() const {
  json::Value n;
  n.set("mode", "data");
  n.set("data", input_.data->source);
  n.set("manifold", input_.model.manifold().key());
  n.set("task_parameterized", input_.model.task_parameterized);
  json::Value ks = json::Value::Array{};
  for (const Gmm<Manifold>& g : input_.model.frames) ks.push_back(static_cast<int>(g.size()));
  n.set("components", std::move(ks));
  n.set("fitting", busy());
  n.set("fit", fit_note_);
  if (input_.model.info.em) {
    const EmReport& em = *input_.model.info.em;
    n.set("em_steps", em.steps);
    n.set("em_converged", em.converged());
    if (!em.average_log_likelihood.empty()) n.set("average_log_likelihood", em.average_log_likelihood.back());
  }
  n.set("panel", view_);
  n.set("panels", [&] {
    json::Value a = json::Value::Array{};
    for (const std::string& h : headings_) a.push_back(h);
    return a;
  }());
  const auto [low, high] = input_range();
  n.set("input_range", json::Value::Array{low, high});
  if (t_) n.set("condition_at", *t_);
  if (const json::Value* c = figure_.numbers.find("conditioned")) n.set("conditioned", (*c)["steps"].at(0));
  json::Value frames = json::Value::Array{};
  for (const TaskParameters<Manifold>& f : input_.frames) frames.push_back(figures::to_json(f.b()));
  n.set("new_frames", std::move(frames));
  json::Value priors = json::Value::Array{}, means = json::Value::Array{};
  for (std::size_t k = 0; k < input_.model.gmm().size(); ++k) {
    priors.push_back(input_.model.gmm().prior(k));
    means.push_back(figures::to_json(input_.model.gmm().component(k).mean()));
  }
  n.set("priors", std::move(priors));
  n.set("means", std::move(means));
  return n;
}

}  // namespace riemlab::gui
