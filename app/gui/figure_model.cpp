#include "app/gui/figure_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "app/gui/difference_panel.hpp"
#include "app/gui/product_teaching.hpp"
#include "engine/manifold/sphere2.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figure_renderer.hpp"

namespace riemlab::gui {
namespace {

std::string panel_title(const render::Scene& scene, int index) {
  for (const render::Label& l : scene.labels) {
    if (!l.anchor_world && !l.text.empty()) return l.text;
  }
  return "panel " + std::to_string(index + 1);
}

}  // namespace

FigureModel::FigureModel(json::Value config, const figures::FigureEntry& entry)
    : config_(std::move(config)), entry_(&entry), parameters_(find_parameters(config_)) {}

std::string FigureModel::title() const {
  return std::string(entry_->name) + ": " + std::string(entry_->caption);
}

EllipseParameters& FigureModel::ellipse(const GaussianSpec& g) {
  const std::string key = g.covariance.text();
  auto it = ellipses_.find(key);
  if (it == ellipses_.end()) {
    it = ellipses_.emplace(key, ellipse_of(matrix_at(config_, g.covariance))).first;
  }
  return it->second;
}

std::string FigureModel::set_ellipse(const GaussianSpec& g, EllipseParameters e) {
  std::string note;
  if (needs_clamping(e)) {
    note = g.covariance.text() + ": a standard deviation of " +
           format(std::min(std::abs(e.sigma1), std::abs(e.sigma2))) +
           " has no Gaussian; clamped to " + format(kMinStdDev);
  }
  e.sigma1 = std::max(std::abs(e.sigma1), kMinStdDev);
  e.sigma2 = std::max(std::abs(e.sigma2), kMinStdDev);
  ellipses_[g.covariance.text()] = e;
  set_matrix(config_, g.covariance, covariance_of(e));
  return note;
}

double FigureModel::ellipse_sigma_scale() const {
  const json::Value* p = config_.find("parameters");
  const json::Value* s = p ? p->find("ellipse_sigma") : nullptr;
  return s && s->is_number() ? s->as_number() : 1.0;
}

std::vector<std::string> FigureModel::view_names() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < figure_->panels.size(); ++i) {
    names.push_back(panel_title(figure_->panels[i], static_cast<int>(i)));
  }
  if (has_difference(*figure_)) names.push_back("difference: true - approximation");
  return names;
}

render::Scene FigureModel::build() {
  // The explorer keeps its own camera and takes the panel's only when it shows another panel, so
  // a rebuild for the panel it shows (every step of a drag) leaves the framing out.
  const bool frame = framed_view_ != view_;
  figure_ = std::make_shared<const figures::Figure>(figures::build_figure(
      *entry_, config_, std::string(entry_->name), frame ? figures::Framing::frame : figures::Framing::skip));
  if (figure_->panels.empty()) throw Error(std::string(entry_->name) + ": the figure has no panel");
  teaching_ = product_teaching(entry_->name, config_, parameters_);
  lens_.reset();
  if (const json::Value* p = config_.find("parameters")) {
    lens_ = ConditioningLens::from_parameters(*p, lens_transport_, lens_t_.value_or(0.0));
  }
  if (lens_) {
    lens_t_ = lens_->t();
    teaching_.emplace(lens_->stepper());
  }
  const int views = static_cast<int>(view_names().size());
  view_ = std::clamp(view_, 0, views - 1);
  render::Scene scene = view_ == static_cast<int>(figure_->panels.size())
                            ? difference_panel(*figure_)
                            : figure_->panels[static_cast<std::size_t>(view_)];
  if (lens_) lens_->draw(scene);
  if (frame) framed_view_ = view_;
  return scene;
}

render::Scene FigureModel::for_view(render::Scene scene, const render::Viewport& view) const {
  return figures::fitted_for(scene, view, view.height);
}

std::vector<Handle> FigureModel::handles() const {
  std::vector<Handle> out;
  const double k = ellipse_sigma_scale();
  for (const GaussianSpec& g : parameters_.gaussians) {
    const Eigen::Vector3d mu = point_at(config_, g.mean);
    out.push_back({g.mean.text(), mu, g.mean.text(), std::nullopt});
    // The ends of the ellipse's axes on the tangent plane at mu (drawn there at k sigma).
    const auto found = ellipses_.find(g.covariance.text());
    const EllipseParameters e = found != ellipses_.end()
                                    ? found->second
                                    : ellipse_of(matrix_at(config_, g.covariance));
    const double a = e.angle_deg * std::numbers::pi / 180.0;
    const S2::Basis basis = S2::tangent_basis(mu);
    const Eigen::Vector2d u1(std::cos(a), std::sin(a)), u2(-std::sin(a), std::cos(a));
    out.push_back({g.covariance.text() + "#axis1", mu + basis * (k * e.sigma1 * u1),
                   g.covariance.text() + " sigma1", mu});
    out.push_back({g.covariance.text() + "#axis2", mu + basis * (k * e.sigma2 * u2),
                   g.covariance.text() + " sigma2", mu});
  }
  for (const JsonPath& p : parameters_.points) out.push_back({p.text(), point_at(config_, p), p.text(), std::nullopt});
  return out;
}

void FigureModel::drag_handle(const std::string& id, const Eigen::Vector3d& to) {
  for (const GaussianSpec& g : parameters_.gaussians) {
    if (id == g.mean.text()) return set_point(config_, g.mean, to);
    const bool first = id == g.covariance.text() + "#axis1";
    const bool second = id == g.covariance.text() + "#axis2";
    if (!first && !second) continue;
    const Eigen::Vector3d mu = point_at(config_, g.mean);
    const Eigen::Vector2d v = S2::tangent_basis(mu).transpose() * (to - mu) / ellipse_sigma_scale();
    EllipseParameters e = ellipse(g);
    const double angle = std::atan2(v.y(), v.x()) * 180.0 / std::numbers::pi;
    if (first) {
      e.sigma1 = v.norm();
      e.angle_deg = angle;
    } else {
      e.sigma2 = v.norm();
      e.angle_deg = angle - 90.0;
    }
    set_ellipse(g, e);
    return;
  }
  for (const JsonPath& p : parameters_.points) {
    if (id == p.text()) return set_point(config_, p, to);
  }
}

std::vector<Toggle> FigureModel::toggles() const {
  std::vector<Toggle> out;
  for (const JsonPath& p : parameters_.switches) {
    const std::string& key = std::get<std::string>(p.steps.back());
    std::string label = key;
    std::replace(label.begin(), label.end(), '_', ' ');
    if (key == "parallel_transport") label += " (T)";
    out.push_back({key, label, value_at(config_, p).as_bool()});
  }
  if (lens_) out.push_back({"parallel_transport", "parallel transport (T)", lens_transport_});
  return out;
}

bool FigureModel::set_toggle(std::string_view name, std::optional<bool> value) {
  // Views: "panel=K" (1-based), "heatmap=true|approximate|difference", "heatmap" cycles.
  const int views = static_cast<int>(view_names().size());
  if (name == "heatmap" && !value) {
    view_ = (view_ + 1) % std::max(views, 1);
    return true;
  }
  if (name.rfind("panel=", 0) == 0) {
    const int k = std::atoi(std::string(name.substr(6)).c_str());
    if (k < 1 || k > views) return false;
    view_ = k - 1;
    return true;
  }
  if (lens_ && name == "parallel_transport") {
    lens_transport_ = value.value_or(!lens_transport_);
    return true;
  }
  if (name == "heatmap=true") {
    view_ = 0;
    return true;
  }
  if (name == "heatmap=approximate" && views >= 2) {
    view_ = 1;
    return true;
  }
  if (name == "heatmap=difference" && has_difference(*figure_)) {
    view_ = static_cast<int>(figure_->panels.size());
    return true;
  }
  for (const JsonPath& p : parameters_.switches) {
    if (std::get<std::string>(p.steps.back()) != name && p.text() != name) continue;
    json::Value& v = value_at(config_, p);
    v = value.value_or(!v.as_bool());
    return true;
  }
  return false;
}

std::string FigureModel::edit(const std::string& path_text, const json::Value& value) {
  const JsonPath path = parse_json_path(path_text);
  json::Value& target = value_at(config_, path);  // throws for an unknown path
  for (const GaussianSpec& g : parameters_.gaussians) {
    if (g.covariance.text() != path.text()) continue;
    if (value.is_object()) {
      EllipseParameters e = ellipse(g);
      e.sigma1 = value.number_or("sigma1", e.sigma1);
      e.sigma2 = value.number_or("sigma2", e.sigma2);
      e.angle_deg = value.number_or("angle", e.angle_deg);
      return set_ellipse(g, e);
    }
    ellipses_.erase(g.covariance.text());  // a raw matrix: the ellipse is read from it again
  }
  target = value;
  parameters_ = find_parameters(config_);
  return "";
}

json::Value FigureModel::numbers() const {
  json::Value out = json::Value::Object{};
  for (const auto& [key, v] : figure_->numbers.as_object()) {
    // (the cameras: the explorer has its own, and frames the figure's only for a new panel)
    if (key == "figure" || key == "caption" || key == "configuration" || key == "cameras") continue;
    out.set(key, v);
  }
  if (lens_) out.set("explorer_conditioning", lens_->numbers());
  return out;
}

}  // namespace riemlab::gui
