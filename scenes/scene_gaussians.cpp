// A scene file's Gaussians on S^2 (docs/scene-format.md): given by a mean and a covariance, or as
// the product of Gaussians defined above (eqs. 12-15), and drawn as their contours on the sphere
// (mapped by Exp) and on the tangent plane at the mean (paper Fig. 1a, 3), a marker at the mean
// and a label.
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenes/scene_builder.hpp"
#include "scenes/scene_limits.hpp"
#include "scenes/sphere_curves.hpp"
#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::scenes::detail {

// How a Gaussian is drawn: its colour, line width and contour levels (standard deviations).
struct GaussianLook {
  render::Color color;
  float width = 0.0f;
  std::vector<double> contours;
};

// Its tangent plane at the mean, if drawn: the half size (0: from the contours) and the opacity.
struct TangentPlaneLook {
  bool shown = false;
  double half_size = 0.0;
  float alpha = 0.25f;
};

namespace {

using render::rgba;

// Default colours of Gaussians, by their index in the file: dark tones that stay visible on both
// colour maps.
const std::array<render::Color, 6> kPalette = {rgba(0.05f, 0.05f, 0.05f), rgba(0.55f, 0.0f, 0.55f),
                                               rgba(0.0f, 0.4f, 0.15f),   rgba(0.45f, 0.25f, 0.0f),
                                               rgba(0.0f, 0.25f, 0.55f),  rgba(0.5f, 0.5f, 0.5f)};

GaussianLook gaussian_look(const json::Value& g, int index) {
  GaussianLook look;
  look.color = g.contains("color") ? read_color(g["color"])
                                   : kPalette[static_cast<std::size_t>(index) % kPalette.size()];
  look.width = static_cast<float>(
      g.contains("width") ? read_positive_at_most(g["width"], render::kMaxPixelSize) : 2.5);
  look.contours = {1.0, 2.0};
  if (const auto* c = g.find("contours")) {
    read_array(*c, kMaxContours);
    look.contours = c->numbers();
    for (double k : look.contours) {
      if (!(k > 0.0 && k <= kMaxContourSigma)) {
        fail(*c, "contour levels (standard deviations) must lie in (0, " +
                     format(kMaxContourSigma) + "], got " + format(k));
      }
    }
  }
  return look;
}

// "tangent_plane": true, false or {half_size, opacity}.
TangentPlaneLook tangent_plane_look(const json::Value& g) {
  TangentPlaneLook plane;
  if (const auto* t = g.find("tangent_plane")) {
    if (t->is_bool()) {
      plane.shown = t->as_bool();
    } else {
      check_members(*t, {"half_size", "opacity"});
      plane.shown = true;
      if (const auto* h = t->find("half_size")) {
        plane.half_size = read_positive_at_most(*h, render::kMaxWorldCoordinate);
      }
      if (const auto* o = t->find("opacity")) {
        plane.alpha = static_cast<float>(o->number());
        if (!(plane.alpha >= 0.0f && plane.alpha <= 1.0f)) fail(*o, "must lie in [0, 1]");
      }
    }
  }
  return plane;
}

// A closed contour line drawn in the Gaussian's colour and width.
render::Polyline contour_line(std::vector<Eigen::Vector3f> points, const GaussianLook& look) {
  render::Polyline line;
  line.points = std::move(points);
  line.closed = true;
  line.color = look.color;
  line.width = look.width;
  return line;
}

}  // namespace

void SceneBuilder::gaussian(const json::Value& g, int index) {
  check_members(g, {"name", "mean", "covariance", "product_of", "parallel_transport", "visible",
                    "color", "width", "contours", "on_sphere", "tangent_plane", "marker",
                    "label"});
  const std::string name = g["name"].string();
  if (out_.gaussians.contains(name)) fail(g["name"], "a Gaussian named '" + name + "' exists");
  std::optional<Gaussian<Sphere2>> made;
  if (const auto* p = g.find("product_of")) {
    if (g.contains("mean") || g.contains("covariance")) {
      fail(g, "give either product_of or mean and covariance, not both");
    }
    std::vector<Gaussian<Sphere2>> factors;
    for (const json::Value& n : read_array(*p, kMaxGaussians)) factors.push_back(named(n));
    if (factors.empty()) fail(*p, "expected the names of at least one Gaussian");
    ProductOptions<Sphere2> options;
    options.parallel_transport = g.bool_or("parallel_transport", true);
    made = with_path(*p, [&] { return riemlab::product(factors, options).gaussian; });
  } else {
    const Eigen::Vector3d mean = read_unit_vector(g["mean"]);
    const Eigen::Matrix2d cov = scene_covariance(g["covariance"], 2, "Gaussian on S2");
    made = with_path(g["covariance"], [&] { return Gaussian<Sphere2>(mean, cov); });
  }
  out_.gaussians.emplace(name, *made);
  if (!g.bool_or("visible", true)) return;
  draw_gaussian(g, *made, index);
}

void SceneBuilder::draw_gaussian(const json::Value& g, const Gaussian<Sphere2>& gaussian, int index) {
  const GaussianLook look = gaussian_look(g, index);
  const Eigen::Vector3d mu = gaussian.mean();
  // The tangent plane at the mean with the contours on it (paper Fig. 1a, 3).
  const TangentPlaneLook plane = tangent_plane_look(g);
  if (plane.shown) draw_tangent_plane(g, gaussian, look, plane);
  // On the sphere, dashed when the plane shows the solid one.
  if (g.bool_or("on_sphere", true)) draw_sphere_contours(g, gaussian, look, plane.shown);
  if (g.bool_or("marker", true)) {
    render::Marker m;
    m.position = mu.cast<float>();
    m.color = look.color;
    m.size = std::min(3.5f * look.width, static_cast<float>(render::kMaxPixelSize));
    scene().markers.push_back(m);
  }
  if (const auto* l = g.find("label")) {
    render::Label label;
    label.text = read_text(*l);
    label.anchor_world = mu.cast<float>();
    label.color = look.color;
    scene().labels.push_back(label);
  }
}

void SceneBuilder::draw_tangent_plane(const json::Value& g, const Gaussian<Sphere2>& gaussian,
                                      const GaussianLook& look, const TangentPlaneLook& plane) {
  const Eigen::Vector3d mu = gaussian.mean();
  const std::vector<double>& contours = look.contours;
  double half_size = plane.half_size;
  const double largest_sd =
      std::sqrt(symmetric_eigen<2>(gaussian.covariance()).values.maxCoeff());
  const double k_max =
      contours.empty() ? 1.0 : *std::max_element(contours.begin(), contours.end());
  if (half_size == 0.0) half_size = std::clamp(1.15 * k_max * largest_sd, 0.15, 1.0);
  // The contours on the plane reach k sigma from the mean, in world units.
  if (!(k_max * largest_sd <= render::kMaxWorldCoordinate)) {
    fail(g, "its contours on the tangent plane reach " + format(k_max * largest_sd) +
                " from the mean, beyond the " + format(render::kMaxWorldCoordinate) +
                " world units a scene may span (a smaller covariance, or no tangent_plane)");
  }
  render::TangentPlane p;
  p.center = mu.cast<float>();
  p.basis = Sphere2::tangent_basis(mu).cast<float>();
  p.half_size = static_cast<float>(half_size);
  p.fill = rgba(0.75f, 0.75f, 0.8f, plane.alpha);
  p.border = rgba(0.35f, 0.35f, 0.4f, std::min(1.0f, plane.alpha + 0.4f));
  scene().tangent_planes.push_back(p);
  for (double k : contours) {
    count_line_points(g, kContourSamples);
    scene().polylines.push_back(contour_line(tangent_contour(gaussian, k, kContourSamples), look));
  }
}

void SceneBuilder::draw_sphere_contours(const json::Value& g, const Gaussian<Sphere2>& gaussian,
                                        const GaussianLook& look, bool dashed) {
  for (double k : look.contours) {
    count_line_points(g, kContourSamples);
    render::Polyline line = contour_line(sphere_contour(gaussian, k, kContourSamples), look);
    line.dashed = dashed;
    line.dash_length = 0.04f;
    line.gap_length = 0.03f;
    scene().polylines.push_back(std::move(line));
  }
}

}  // namespace riemlab::scenes::detail
