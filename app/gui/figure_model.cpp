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
    : config_(std::move(config)), entry_(&entry) {}

FigureModel::FigureModel(const FigureModel& other)
    : SceneModel(other),
      config_(other.config_),
      entry_(other.entry_),
      parameters_(other.parameters_ ? other.parameters_->clone() : nullptr),
      moved_(other.moved_),
      ellipses_(other.ellipses_),
      figure_(other.figure_),
      view_(other.view_),
      framed_view_(other.framed_view_),
      teaching_(other.teaching_),
      lens_(other.lens_),
      lens_transport_(other.lens_transport_),
      lens_t_(other.lens_t_) {}

std::string FigureModel::title() const {
  return std::string(entry_->name) + ": " + std::string(entry_->caption);
}

EllipseParameters FigureModel::ellipse(const FigureFields::Gaussian& g) const {
  const auto it = ellipses_.find(g.covariance_path());
  return it != ellipses_.end() ? it->second : ellipse_of(*g.covariance);
}

std::string FigureModel::set_ellipse(const FigureFields::Gaussian& g, EllipseParameters e) {
  std::string note;
  if (needs_clamping(e)) {
    note = g.covariance_path() + ": a standard deviation of " +
           format(std::min(std::abs(e.sigma1), std::abs(e.sigma2))) +
           " has no Gaussian; clamped to " + format(kMinStdDev);
  }
  e.sigma1 = std::max(std::abs(e.sigma1), kMinStdDev);
  e.sigma2 = std::max(std::abs(e.sigma2), kMinStdDev);
  ellipses_[g.covariance_path()] = e;
  *g.covariance = covariance_of(e);
  moved(g.covariance_path());
  return note;
}

double FigureModel::ellipse_sigma_scale(const FigureFields& f) {
  for (const FigureFields::Scalar& s : f.scalars)
    if (s.path == "parameters.ellipse_sigma") return s.value;
  return 1.0;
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
  const std::string source(entry_->name);
  if (!parameters_) {
    parameters_ = figures::read_figure(*entry_, config_, source);
    moved_.clear();
  }
  // The explorer keeps its own camera and takes the panel's only when it shows another panel, so
  // a rebuild for the panel it shows (every step of a drag) leaves the framing out.
  const bool frame = framed_view_ != view_;
  figure_ = std::make_shared<const figures::Figure>(
      figures::build_figure(*parameters_, source, frame ? figures::Framing::frame : figures::Framing::skip));
  if (figure_->panels.empty()) throw Error(source + ": the figure has no panel");
  const FigureFields f = fields();
  teaching_.reset();
  if (f.product) teaching_ = product_teaching(*f.product);
  lens_.reset();
  if (f.conditioning) {
    const FigureFields::Conditioning& c = *f.conditioning;
    TimeSphere::Point mean;
    mean[0] = c.t;
    mean.tail<3>() = c.x;
    lens_.emplace(Gaussian<TimeSphere>(mean, c.covariance), c.t_min, c.t_max, c.steps, lens_transport_,
                  lens_t_.value_or(0.0));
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
  // One panel at the view's height, whole in its width (figures::fitted_for).
  return figures::fitted_for(scene, view, view.height, figure_->design_height / figures::grid_rows(*figure_),
                             figures::panel_aspect(*figure_));
}

std::vector<Handle> FigureModel::handles() const {
  std::vector<Handle> out;
  const FigureFields f = fields();
  const double k = ellipse_sigma_scale(f);
  for (const FigureFields::Gaussian& g : f.gaussians) {
    const Eigen::Vector3d& mu = *g.mean;
    out.push_back({g.mean_path(), mu, g.mean_path(), std::nullopt});
    // The ends of the ellipse's axes on the tangent plane at mu (drawn there at k sigma).
    const EllipseParameters e = ellipse(g);
    const double a = e.angle_deg * std::numbers::pi / 180.0;
    const S2::Basis basis = S2::tangent_basis(mu);
    const Eigen::Vector2d u1(std::cos(a), std::sin(a)), u2(-std::sin(a), std::cos(a));
    const std::string c = g.covariance_path();
    out.push_back({c + "#axis1", mu + basis * (k * e.sigma1 * u1), c + " sigma1", mu});
    out.push_back({c + "#axis2", mu + basis * (k * e.sigma2 * u2), c + " sigma2", mu});
  }
  for (const FigureFields::Point& p : f.points) out.push_back({p.path, *p.x, p.path, std::nullopt});
  return out;
}

void FigureModel::drag_handle(const std::string& id, const Eigen::Vector3d& to) {
  if (!(to.allFinite() && to.norm() > 1e-12)) return;  // (no direction: nothing moves)
  const FigureFields f = fields();
  for (const FigureFields::Gaussian& g : f.gaussians) {
    if (id == g.mean_path()) {
      *g.mean = to.normalized();
      return moved(g.mean_path());
    }
    const bool first = id == g.covariance_path() + "#axis1";
    const bool second = id == g.covariance_path() + "#axis2";
    if (!first && !second) continue;
    const Eigen::Vector3d& mu = *g.mean;
    const Eigen::Vector2d v = S2::tangent_basis(mu).transpose() * (to - mu) / ellipse_sigma_scale(f);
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
  for (const FigureFields::Point& p : f.points) {
    if (id != p.path) continue;
    *p.x = to.normalized();
    return moved(p.path);
  }
}

std::vector<Toggle> FigureModel::toggles() const {
  std::vector<Toggle> out;
  for (const FigureFields::Toggle& t : fields().toggles) {
    const std::string key = t.key();
    std::string label = key;
    std::replace(label.begin(), label.end(), '_', ' ');
    if (key == "parallel_transport") label += " (T)";
    out.push_back({key, label, *t.on});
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
  for (const FigureFields::Toggle& t : fields().toggles) {
    if (t.key() != name && t.path != name) continue;
    *t.on = value.value_or(!*t.on);
    moved(t.path);
    return true;
  }
  return false;
}

std::string FigureModel::edit(const std::string& path_text, const json::Value& value) {
  const JsonPath path = parse_json_path(path_text);
  const FigureFields f = fields();
  for (const FigureFields::Gaussian& g : f.gaussians) {
    if (g.covariance_path() != path.text()) continue;
    if (value.is_object()) {  // {"sigma1", "sigma2", "angle"}: the ellipse, changed in place
      EllipseParameters e = ellipse(g);
      e.sigma1 = value.number_or("sigma1", e.sigma1);
      e.sigma2 = value.number_or("sigma2", e.sigma2);
      e.angle_deg = value.number_or("angle", e.angle_deg);
      return set_ellipse(g, e);
    }
  }
  // Anything else goes into the file, which is read again by the next build: checked as a file.
  config_ = written();
  const bool declared = std::any_of(f.scalars.begin(), f.scalars.end(),
                                    [&](const FigureFields::Scalar& s) { return s.path == path.text(); });
  // (a number the figure declares may be a default the file does not write)
  json::Value& target = declared ? member_at(config_, path.text()) : value_at(config_, path);
  target = value;
  ellipses_.erase(path.text());  // a raw covariance: its ellipse is read from it again
  parameters_.reset();
  moved_.clear();
  return "";
}

json::Value FigureModel::written() const {
  json::Value out = config_;
  const FigureFields f = fields();
  for (const FigureFields::Gaussian& g : f.gaussians) {
    if (moved_.count(g.mean_path())) write_point(out, g.mean_path(), *g.mean);
    if (moved_.count(g.covariance_path())) write_matrix(out, g.covariance_path(), *g.covariance);
  }
  for (const FigureFields::Point& p : f.points)
    if (moved_.count(p.path)) write_point(out, p.path, *p.x);
  for (const FigureFields::Toggle& t : f.toggles)
    if (moved_.count(t.path)) write_bool(out, t.path, *t.on);
  return out;
}

json::Value FigureModel::to_json() const { return written(); }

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
