#include "app/gui/figure_model.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figure_renderer.hpp"
#include "engine/typed/product.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab::gui {
namespace {

// Parameters that are points on S^2: drawn as ringed handles and dragged along the sphere.
constexpr const char* kPointKeys[] = {"initial", "g", "h", "b", "point", "start", "x", "new_start", "new_end"};

bool is_numbers(const json::Value& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const json::Value& e : v.as_array()) {
    if (!e.is_number()) return false;
  }
  return true;
}

bool is_matrix(const json::Value& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const json::Value& row : v.as_array()) {
    if (!is_numbers(row, n)) return false;
  }
  return true;
}

bool is_point_key(std::string_view key) {
  for (const char* k : kPointKeys) {
    if (key == k) return true;
  }
  return false;
}

JsonPath child(const JsonPath& parent, std::variant<std::string, std::size_t> step) {
  JsonPath p = parent;
  p.steps.push_back(std::move(step));
  return p;
}

double rounded(double x) { return std::round(x * 1e6) / 1e6; }

std::string panel_title(const render::Scene& scene, int index) {
  for (const render::Label& l : scene.labels) {
    if (!l.anchor_world && !l.text.empty()) return l.text;
  }
  return "panel " + std::to_string(index + 1);
}

Eigen::Matrix2d matrix2(const json::Value& v) {
  const std::vector<std::vector<double>> m = v.matrix();
  Eigen::Matrix2d out;
  out << m[0][0], m[0][1], m[1][0], m[1][1];
  return out;
}

// Covariances keep 1e-12: a clamped standard deviation of 1e-3 has a variance of 1e-6.
json::Value matrix_json(const Eigen::Matrix2d& m) {
  const auto r = [](double x) { return std::round(x * 1e12) / 1e12; };
  return json::Value::Array{json::Value::Array{r(m(0, 0)), r(m(0, 1))},
                            json::Value::Array{r(m(1, 0)), r(m(1, 1))}};
}

}  // namespace

FigureModel::FigureModel(json::Value config, const figures::FigureEntry& entry)
    : config_(std::move(config)), entry_(&entry) {
  discover();
}

std::string FigureModel::title() const {
  return std::string(entry_->name) + ": " + std::string(entry_->caption);
}

void FigureModel::discover() {
  gaussians_.clear();
  points_.clear();
  switches_.clear();
  scalars_.clear();
  const JsonPath root{{std::string("parameters")}};
  const json::Value* parameters = config_.find("parameters");
  if (parameters == nullptr || !parameters->is_object()) return;
  for (const auto& [key, v] : parameters->as_object()) {
    if (v.is_number()) scalars_.push_back(child(root, key));
  }
  // Depth-first through objects and arrays of objects.
  const auto walk = [&](auto&& self, const json::Value& v, const JsonPath& path) -> void {
    if (v.is_object()) {
      const json::Value* mean = v.find("mean");
      const json::Value* cov = v.find("covariance");
      if (mean && cov && is_numbers(*mean, 3) && is_matrix(*cov, 2)) {
        gaussians_.push_back({child(path, std::string("mean")), child(path, std::string("covariance"))});
      }
      for (const auto& [key, member] : v.as_object()) {
        if (key == "mean" || key == "covariance") continue;
        if (member.is_bool()) switches_.push_back(child(path, key));
        if (is_point_key(key) && is_numbers(member, 3)) points_.push_back(child(path, key));
        if (key == "starts" && member.is_array()) {
          for (std::size_t i = 0; i < member.size(); ++i) {
            if (is_numbers(member.at(i), 3)) points_.push_back(child(child(path, key), i));
          }
          continue;
        }
        self(self, member, child(path, key));
      }
    } else if (v.is_array()) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (v.at(i).is_object()) self(self, v.at(i), child(path, i));
      }
    }
  };
  walk(walk, *parameters, root);
}

Eigen::Vector3d FigureModel::point_at(const JsonPath& path) const {
  return figures::read_sphere_point(value_at(config_, path));
}

void FigureModel::set_point(const JsonPath& path, const Eigen::Vector3d& x) {
  const Eigen::Vector3d u = x.normalized();
  value_at(config_, path) = json::Value::Array{rounded(u.x()), rounded(u.y()), rounded(u.z())};
}

EllipseParameters& FigureModel::ellipse(const GaussianSpec& g) {
  const std::string key = g.covariance.text();
  auto it = ellipses_.find(key);
  if (it == ellipses_.end()) {
    it = ellipses_.emplace(key, ellipse_of(matrix2(value_at(config_, g.covariance)))).first;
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
  value_at(config_, g.covariance) = matrix_json(covariance_of(e));
  return note;
}

double FigureModel::ellipse_sigma_scale() const {
  const json::Value* p = config_.find("parameters");
  const json::Value* s = p ? p->find("ellipse_sigma") : nullptr;
  return s && s->is_number() ? s->as_number() : 1.0;
}

bool FigureModel::has_difference() const {
  if (figure_.panels.size() < 2) return false;
  const auto& a = figure_.panels[0].sphere.heatmap;
  const auto& b = figure_.panels[1].sphere.heatmap;
  return a && b && a->field.combine == render::FieldCombine::sum &&
         b->field.combine == render::FieldCombine::sum &&
         a->field.terms.size() + b->field.terms.size() <= static_cast<std::size_t>(render::kMaxFieldTerms);
}

// Left minus right: each right-hand term c - 1/2 u^T P u enters as -c + 1/2 u^T P u, which is a
// term of the same form with constant -c and precision -P.
render::Scene FigureModel::difference_panel() const {
  render::Scene scene = figure_.panels[1];
  render::Heatmap& h = *scene.sphere.heatmap;
  h.field = figure_.panels[0].sphere.heatmap->field;
  for (render::FieldTerm t : figure_.panels[1].sphere.heatmap->field.terms) {
    t.constant = -t.constant;
    t.precision = -t.precision;
    h.field.terms.push_back(t);
  }
  // A symmetric range around 0 from the largest difference on a Fibonacci sphere.
  float largest = 1e-6f;
  constexpr int kSamples = 4000;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSamples; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kSamples, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3f x(static_cast<float>(r * std::cos(golden * i)),
                            static_cast<float>(r * std::sin(golden * i)), static_cast<float>(z));
    float d = 0.0f;
    for (const render::FieldTerm& t : h.field.terms) {
      const Eigen::Vector3f y = t.rotation.transpose() * x;
      const float s = std::hypot(y.x(), y.y());
      const float angle = std::atan2(s, y.z());
      const Eigen::Vector2f dir = s > 1e-20f ? Eigen::Vector2f(y.x() / s, y.y() / s) : Eigen::Vector2f(1, 0);
      d += t.constant - 0.5f * angle * angle * dir.dot(t.precision * dir);
    }
    if (std::isfinite(d)) largest = std::max(largest, std::abs(d));
  }
  h.low = -largest;
  h.high = largest;
  h.colorbar = true;
  h.colorbar_label = "true - approximation";
  for (render::Label& l : scene.labels) {
    if (!l.anchor_world) {
      l.text = "difference: true - approximation";
      break;
    }
  }
  return scene;
}

std::vector<std::string> FigureModel::view_names() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < figure_.panels.size(); ++i) {
    names.push_back(panel_title(figure_.panels[i], static_cast<int>(i)));
  }
  if (has_difference()) names.push_back("difference: true - approximation");
  return names;
}

void FigureModel::make_teaching() {
  teaching_.reset();
  // The product of the figure's Gaussians (Fig. 3): Gauss-Newton of eqs. (12)-(15).
  const json::Value* parameters = config_.find("parameters");
  if (parameters == nullptr || !parameters->contains("gaussians") || entry_->name.substr(0, 4) != "fig3") {
    return;
  }
  std::vector<Gaussian<S2>> gs;
  for (const GaussianSpec& g : gaussians_) {
    if (g.mean.text().rfind("parameters.gaussians[", 0) != 0) continue;
    gs.emplace_back(point_at(g.mean), matrix2(value_at(config_, g.covariance)));
  }
  if (gs.size() < 2) return;
  const Eigen::Vector3d initial =
      parameters->contains("initial") ? figures::read_sphere_point((*parameters)["initial"]) : gs[0].mean();
  teaching_.emplace("product of Gaussians (eqs. 12-15)", initial, [gs](const Eigen::Vector3d& at) {
    ProductOptions<S2> one;
    one.gauss_newton.max_iterations = 1;
    one.gauss_newton.throw_if_not_converged = false;
    one.initial = at;
    return Eigen::Vector3d(product<S2>(gs, one).gaussian.mean());
  });
}

render::Scene FigureModel::build() {
  figure_ = figures::build_figure(*entry_, config_, std::string(entry_->name));
  if (figure_.panels.empty()) throw Error(std::string(entry_->name) + ": the figure has no panel");
  make_teaching();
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
  render::Scene scene = view_ == static_cast<int>(figure_.panels.size())
                            ? difference_panel()
                            : figure_.panels[static_cast<std::size_t>(view_)];
  if (lens_) lens_->draw(scene);
  return scene;
}

render::Scene FigureModel::for_view(render::Scene scene, const render::Viewport& view) const {
  return figures::fitted_for(scene, view, view.height);
}

std::vector<Handle> FigureModel::handles() const {
  std::vector<Handle> out;
  const double k = ellipse_sigma_scale();
  for (const GaussianSpec& g : gaussians_) {
    const Eigen::Vector3d mu = point_at(g.mean);
    out.push_back({g.mean.text(), mu, g.mean.text(), std::nullopt});
    // The ends of the ellipse's axes on the tangent plane at mu (drawn there at k sigma).
    const auto found = ellipses_.find(g.covariance.text());
    const EllipseParameters e = found != ellipses_.end()
                                    ? found->second
                                    : ellipse_of(matrix2(value_at(config_, g.covariance)));
    const double a = e.angle_deg * std::numbers::pi / 180.0;
    const S2::Basis basis = S2::tangent_basis(mu);
    const Eigen::Vector2d u1(std::cos(a), std::sin(a)), u2(-std::sin(a), std::cos(a));
    out.push_back({g.covariance.text() + "#axis1", mu + basis * (k * e.sigma1 * u1),
                   g.covariance.text() + " sigma1", mu});
    out.push_back({g.covariance.text() + "#axis2", mu + basis * (k * e.sigma2 * u2),
                   g.covariance.text() + " sigma2", mu});
  }
  for (const JsonPath& p : points_) out.push_back({p.text(), point_at(p), p.text(), std::nullopt});
  return out;
}

void FigureModel::drag_handle(const std::string& id, const Eigen::Vector3d& to) {
  for (const GaussianSpec& g : gaussians_) {
    if (id == g.mean.text()) return set_point(g.mean, to);
    const bool first = id == g.covariance.text() + "#axis1";
    const bool second = id == g.covariance.text() + "#axis2";
    if (!first && !second) continue;
    const Eigen::Vector3d mu = point_at(g.mean);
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
  for (const JsonPath& p : points_) {
    if (id == p.text()) return set_point(p, to);
  }
}

std::vector<Toggle> FigureModel::toggles() const {
  std::vector<Toggle> out;
  for (const JsonPath& p : switches_) {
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
  if (name == "heatmap=difference" && has_difference()) {
    view_ = static_cast<int>(figure_.panels.size());
    return true;
  }
  for (const JsonPath& p : switches_) {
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
  for (const GaussianSpec& g : gaussians_) {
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
  discover();
  return "";
}

bool FigureModel::edit_parameters() {
  bool changed = false;
  if (figure_.panels.size() > 1) {
    const std::vector<std::string> names = view_names();
    const char* shown = names[static_cast<std::size_t>(std::clamp(view_, 0, static_cast<int>(names.size()) - 1))].c_str();
    if (ImGui::BeginCombo(has_difference() ? "heatmap (H)" : "panel", shown)) {
      for (int i = 0; i < static_cast<int>(names.size()); ++i) {
        if (ImGui::Selectable(names[static_cast<std::size_t>(i)].c_str(), i == view_)) {
          view_ = i;
          changed = true;
        }
      }
      ImGui::EndCombo();
    }
  }
  for (const GaussianSpec& g : gaussians_) {
    ImGui::PushID(g.mean.text().c_str());
    std::string name = g.mean.text();
    name = name.substr(0, name.size() - 5);  // without ".mean"
    if (name.rfind("parameters.", 0) == 0) name = name.substr(11);
    ImGui::TextUnformatted(name.c_str());
    Eigen::Vector3d mu = point_at(g.mean);
    float m[3] = {static_cast<float>(mu.x()), static_cast<float>(mu.y()), static_cast<float>(mu.z())};
    if (ImGui::DragFloat3("mean", m, 0.005f, -1.0f, 1.0f, "%.3f")) {
      const Eigen::Vector3d x(m[0], m[1], m[2]);
      if (x.norm() > 1e-6) {
        set_point(g.mean, x);
        changed = true;
      }
    }
    EllipseParameters e = ellipse(g);
    float s[2] = {static_cast<float>(e.sigma1), static_cast<float>(e.sigma2)};
    float angle = static_cast<float>(e.angle_deg);
    bool edited = ImGui::DragFloat2("sigma 1, 2", s, 0.002f, 0.0f, 3.0f, "%.3f");
    edited |= ImGui::DragFloat("angle (deg)", &angle, 0.5f, -180.0f, 180.0f, "%.1f");
    if (edited) {
      e.sigma1 = s[0];
      e.sigma2 = s[1];
      e.angle_deg = angle;
      set_ellipse(g, e);
      changed = true;
    }
    ImGui::PopID();
  }
  for (const JsonPath& p : points_) {
    ImGui::PushID(p.text().c_str());
    Eigen::Vector3d x = point_at(p);
    float v[3] = {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z())};
    std::string label = p.text();
    if (label.rfind("parameters.", 0) == 0) label = label.substr(11);
    if (ImGui::DragFloat3(label.c_str(), v, 0.005f, -1.0f, 1.0f, "%.3f")) {
      const Eigen::Vector3d y(v[0], v[1], v[2]);
      if (y.norm() > 1e-6) {
        set_point(p, y);
        changed = true;
      }
    }
    ImGui::PopID();
  }
  if (lens_) {
    float t = static_cast<float>(lens_->t());
    if (ImGui::SliderFloat("input t", &t, static_cast<float>(lens_->t_min()),
                           static_cast<float>(lens_->t_max()), "%.2f")) {
      lens_t_ = t;
      changed = true;
    }
  }
  for (const JsonPath& p : scalars_) {
    double x = value_at(config_, p).as_number();
    const std::string& key = std::get<std::string>(p.steps.back());
    if (ImGui::InputDouble(key.c_str(), &x, 0.0, 0.0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      value_at(config_, p) = x;
      changed = true;
    }
  }
  return changed;
}

json::Value FigureModel::numbers() const {
  json::Value out = json::Value::Object{};
  for (const auto& [key, v] : figure_.numbers.as_object()) {
    if (key == "figure" || key == "caption" || key == "configuration") continue;
    out.set(key, v);
  }
  if (lens_) out.set("explorer_conditioning", lens_->numbers());
  return out;
}

}  // namespace riemlab::gui
