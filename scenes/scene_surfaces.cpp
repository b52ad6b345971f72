// A scene file's surfaces (docs/scene-format.md): the unit sphere, its colour and opacity, and its
// heatmap (a Gaussian's, a product's or a mixture's density, sphere_field.hpp, with its colour
// range and colour bar); and ellipsoids, the sigma-level sets of 3-D covariances.
#include <Eigen/Cholesky>

#include <cmath>
#include <utility>
#include <vector>

#include "scenes/scene_builder.hpp"
#include "scenes/scene_limits.hpp"
#include "scenes/sphere_field.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::scenes::detail {

void SceneBuilder::sphere(const json::Value& s) {
  check_members(s, {"visible", "color", "opacity", "heatmap"});
  render::SphereSurface& out = scene().sphere;
  out.visible = s.bool_or("visible", true);
  if (const auto* c = s.find("color")) out.color = read_color(*c);
  if (const auto* o = s.find("opacity")) {
    const double a = o->number();
    if (!(a >= 0.0 && a <= 1.0)) fail(*o, "must lie in [0, 1]");
    out.color[3] = static_cast<float>(a);
  }
  if (const auto* h = s.find("heatmap")) heatmap(*h);
}

void SceneBuilder::heatmap(const json::Value& h) {
  check_members(h, {"field", "gaussians", "weights", "colormap", "range", "colorbar", "label"});
  SphereFieldModel model;
  model.kind = static_cast<FieldKind>(read_choice(h["field"], {"gaussian", "product", "mixture"}));
  const json::Value& names = h["gaussians"];
  for (const json::Value& n : read_array(names, render::kMaxFieldTerms)) {
    model.gaussians.push_back(named(n));
  }
  if (model.gaussians.empty()) fail(names, "expected the names of at least one Gaussian");
  if (model.gaussians.size() > static_cast<std::size_t>(render::kMaxFieldTerms)) {
    fail(names, "at most " + std::to_string(render::kMaxFieldTerms) + " Gaussians");
  }
  if (model.kind == FieldKind::gaussian && model.gaussians.size() != 1) {
    fail(names, "field \"gaussian\" takes exactly one Gaussian");
  }
  if (model.kind == FieldKind::mixture) {
    const json::Value& w = h["weights"];
    std::vector<double> weights = w.numbers(model.gaussians.size());
    with_path(w, [&] { model.set_weights(std::move(weights)); });
  } else if (h.contains("weights")) {
    fail(h["weights"], "weights belong to a \"mixture\" field only");
  }
  render::Heatmap out;
  out.field = model.to_render();
  if (const auto* c = h.find("colormap")) {
    out.colormap = read_choice(*c, {"paper", "viridis"}) == 1 ? render::Colormap::viridis
                                                              : render::Colormap::paper;
  }
  const json::Value* range = h.find("range");
  if (range == nullptr || range->is_string()) {
    // "auto": over the part of the sphere the file's camera sees; "auto_sphere": everywhere.
    const int mode = range == nullptr ? 0 : read_choice(*range, {"auto", "auto_sphere"});
    const auto [lo, hi] = with_path(h, [&] { return model.range(mode == 0 ? &scene().camera : nullptr); });
    out.low = static_cast<float>(lo);
    out.high = static_cast<float>(hi);
  } else {
    const Eigen::Vector2d r = read_range(*range);
    out.low = static_cast<float>(r[0]);
    out.high = static_cast<float>(r[1]);
  }
  out.colorbar = h.bool_or("colorbar", true);
  if (const auto* l = h.find("label")) out.colorbar_label = read_text(*l);
  scene().sphere.heatmap = std::move(out);
  out_.field = std::move(model);
}

void SceneBuilder::ellipsoid(const json::Value& e) {
  check_members(e, {"center", "covariance", "sigma", "color"});
  render::Ellipsoid out;
  out.center = read_position(e["center"]).cast<float>();
  const Eigen::Matrix3d checked = scene_covariance(e["covariance"], 3, "ellipsoid");
  const double sigma =
      e.contains("sigma") ? read_positive_at_most(e["sigma"], kMaxContourSigma) : 1.0;
  const double extent =
      sigma * std::sqrt(symmetric_eigen<3>(checked).values.maxCoeff());
  if (!(extent <= render::kMaxWorldCoordinate)) {
    fail(e["covariance"], "the ellipsoid reaches " + format(extent) + " from its centre, beyond the " +
                              format(render::kMaxWorldCoordinate) + " world units a scene may span");
  }
  const Eigen::Matrix3d l = Eigen::LLT<Eigen::Matrix3d>(checked).matrixL();
  out.transform = (sigma * l).cast<float>();  // unit sphere -> {x : x^T Sigma^-1 x = sigma^2}
  if (const auto* c = e.find("color")) out.color = read_color(*c);
  scene().ellipsoids.push_back(out);
}

}  // namespace riemlab::scenes::detail
