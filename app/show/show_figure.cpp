// The figure of `riemlab show` (show_figure.hpp): the panels of every factor in a grid, the
// title on the first, the spheres framed together (one size), each orientation panel on its own.
#include "app/show/show_figure.hpp"

#include <filesystem>

#include "scenes/figures/figure_renderer.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/framing.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/camera_json.hpp"
#include "app/show/show_notes.hpp"
#include "app/show/show_prepare.hpp"

namespace riemlab::show {
namespace {

namespace style = figures::style;

std::string title(const ShowInput& in) {
  const learn::Model& model = in.model;
  std::string ks;
  for (std::size_t j = 0; j < model.frames.size(); ++j) ks += (j ? ", " : "") + std::to_string(model.frames[j].size());
  const std::string what = model.task_parameterized
                               ? "a TP-GMM of " + std::to_string(model.frames.size()) + " frames (K = " + ks + ")"
                               : "a GMM (K = " + ks + ")";
  std::string on;
  for (int f = 0; f < model.manifold().factor_count(); ++f) on += (f ? " × " : "") + factor_symbol(model.manifold(), f);
  return literal_text(std::filesystem::path(in.model_source).filename().string()) + ": " + what + " on " + on;
}

json::Value model_numbers(const Drawn& d) {
  json::Value out = json::Value::Array{};
  for (const DrawnModel& m : d.models) {
    json::Value v;
    v.set("frame", m.name);
    json::Value priors = json::Value::Array{}, means = json::Value::Array{}, covariances = json::Value::Array{};
    for (std::size_t k = 0; k < m.gmm.size(); ++k) {
      priors.push_back(m.gmm.prior(k));
      means.push_back(figures::to_json(m.gmm.component(k).mean()));
      covariances.push_back(figures::to_json(m.gmm.component(k).covariance()));
    }
    v.set("priors", std::move(priors));
    v.set("means", std::move(means));
    v.set("covariances", std::move(covariances));
    out.push_back(std::move(v));
  }
  return out;
}

json::Value layout_numbers(const Drawn& d) {
  json::Value v;
  v.set("columns", d.layout.columns);
  v.set("rows", d.layout.rows);
  v.set("axis_factor", d.layout.axis);
  v.set("axis", d.axis_name);
  json::Value panels = json::Value::Array{};
  for (const PanelPlan& p : d.layout.panels) {
    json::Value q;
    q.set("factor", p.factor);
    q.set("kind", kind_name(p.kind));
    q.set("position_factor", p.position_factor);
    panels.push_back(std::move(q));
  }
  v.set("panels", std::move(panels));
  return v;
}

json::Value header(const ShowInput& in, const Drawn& d, const ShowOptions& o) {
  json::Value n;
  n.set("figure", o.name);
  n.set("caption", title(in));
  n.set("model", in.model_source);
  n.set("manifold", d.m.key());
  n.set("task_parameterized", in.model.task_parameterized);
  n.set("view", in.model.task_parameterized ? (d.local_view ? "each frame's own coordinates" : "the new frames") : "global");
  n.set("layout", layout_numbers(d));
  json::Value data;
  data.set("file", in.data ? in.data->source : std::string());
  data.set("demonstrations", static_cast<double>(d.demonstrations));
  data.set("samples", static_cast<double>(d.data_samples));
  data.set("drawn", !d.data_hidden && d.demonstrations > 0);
  n.set("data", std::move(data));
  n.set("models", model_numbers(d));
  if (d.reproduction) {
    json::Value r = learn::reproduction_json(d.reproduction->source);
    r.set("source", in.reproduction_source);
    n.set("reproduction", std::move(r));
  }
  if (d.conditioned) n.set("conditioned", learn::reproduction_json(d.conditioned->source));
  return n;
}

}  // namespace

int axis_factor(const ShowInput& input) {
  const Manifold& m = input.model.manifold();
  if (m.factor_count() < 2) return -1;
  if (input.reproduction) {
    const std::vector<int>& in = input.reproduction->split.input_factors();
    return in.size() == 1 && m.factor(in.front()).name() == "R1" ? in.front() : -1;
  }
  return m.factor(0).name() == "R1" ? 0 : -1;
}

ShowInput with_reproduction(ShowInput input, int steps) {
  if (!input.reproduction) input.reproduction = default_reproduction(input, steps, input.reproduction_source);
  return input;
}

figures::Figure build_show_figure(const ShowInput& input, const ShowOptions& options) {
  const Drawn d = prepare_drawn(input, options);
  figures::Figure fig;
  fig.name = options.name;
  std::vector<int> spheres;
  json::Value panels = json::Value::Array{};
  for (const PanelPlan& plan : d.layout.panels) {
    BuiltPanel p = plan.kind == PanelKind::chart ? chart_panel(d, plan)
                   : plan.kind == PanelKind::sphere ? sphere_panel(d, plan) : orientation_panel(d, plan);
    if (plan.kind == PanelKind::sphere) spheres.push_back(static_cast<int>(fig.panels.size()));
    fig.panels.push_back(std::move(p.scene));
    panels.push_back(std::move(p.numbers));
  }
  style::add_title(fig.panels.front(), title(input));
  fig.columns = d.layout.columns;
  fig.design_height = figures::kDesignHeight * d.layout.rows;
  fig.aspect = static_cast<double>(d.layout.columns) / d.layout.rows;
  if (!spheres.empty()) figures::frame_panels(fig, spheres);
  for (std::size_t i = 0; i < d.layout.panels.size(); ++i)
    if (d.layout.panels[i].kind == PanelKind::orientation) figures::frame_panels(fig, {static_cast<int>(i)});
  for (std::size_t i = 0; i < fig.panels.size(); ++i)
    panels.at(i).set("camera", scenes::camera_to_json(fig.panels[i].camera));
  fig.numbers = header(input, d, options);
  fig.numbers.set("panels", std::move(panels));
  if (d.reproduction) figures::record_convergence(fig, "GMR", "the reproduction's steps", d.reproduction->source.reports);
  return fig;
}

}  // namespace riemlab::show
