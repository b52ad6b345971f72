// An S^2 factor of a show figure: the sphere with the demonstrations on it, each component's
// 1 σ ellipse on its tangent plane (as the paper draws Gaussians, Fig. 3), and the reproduction's
// means with its tube: its 1 σ contours mapped onto the sphere (Exp of the tangent ellipse) at
// evenly spaced steps, as Fig. 5c draws GMR.
#include <algorithm>
#include <cmath>

#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "app/show/show_drawn.hpp"
#include "app/show/show_notes.hpp"

namespace riemlab::show {
namespace {

using Vec3 = Eigen::Vector3d;
using figures::polyline;
using figures::to_float;
namespace style = figures::style;

constexpr std::size_t kMaxLabelledComponents = 12;

Gaussian<S2> sphere_gaussian(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance) {
  return Gaussian<S2>(Vec3(mean), Eigen::Matrix2d(covariance));
}

void draw_data(render::Scene& scene, const Drawn& d, int at, std::vector<Vec3>& focus) {
  for (const DrawnDemo& demo : d.demos) {
    std::vector<Eigen::Vector3f> line;
    for (Eigen::Index s = 0; s < demo.points.cols(); ++s) {
      line.push_back(to_float(demo.points.block<3, 1>(at, s)));
      if (s % 10 == 0) focus.push_back(demo.points.block<3, 1>(at, s));
    }
    scene.polylines.push_back(polyline(std::move(line), demo.colour, 2.0f));
  }
}

json::Value draw_models(render::Scene& scene, const Drawn& d, int f, std::vector<Vec3>& focus) {
  json::Value out = json::Value::Array{};
  std::size_t count = 0;
  for (const DrawnModel& model : d.models) count += model.gmm.size();
  for (const DrawnModel& model : d.models) {
    for (std::size_t k = 0; k < model.gmm.size(); ++k) {
      const Gaussian<S2> g = Gaussian<S2>(factor_marginal(model.gmm.component(k), f));
      const Eigen::Matrix2d& c = g.covariance();
      const double largest = std::sqrt(0.5 * (c(0, 0) + c(1, 1)) + std::hypot(0.5 * (c(0, 0) - c(1, 1)), c(0, 1)));
      render::TangentPlane plane = figures::tangent_plane(g.mean(), std::clamp(2.2 * largest, 0.1, 0.6));
      plane.fill.w() = 0.18f;
      scene.tangent_planes.push_back(plane);
      scene.polylines.push_back(polyline(figures::tangent_ellipse(g, 1.0), model.colour, 3.0f, false, true));
      scene.markers.push_back(figures::marker(g.mean(), model.colour, 10.0f));
      if (count <= kMaxLabelledComponents && model.name.empty())
        scene.labels.push_back(figures::label("μ_{" + std::to_string(k + 1) + "}", g.mean(), style::kLabelSize, model.colour));
      focus.push_back(g.mean());
      json::Value v;
      v.set("frame", model.name);
      v.set("mean", figures::to_json(g.mean()));
      v.set("covariance", figures::to_json(g.covariance()));
      out.push_back(std::move(v));
    }
  }
  return out;
}

// The track's means on the sphere and, at up to `marks` steps, their 1 σ contours.
json::Value draw_track(render::Scene& scene, const Track& t, int f, int marks, const render::Color& colour,
                       float width, std::vector<Vec3>& focus) {
  json::Value means = json::Value::Array{};
  std::vector<Eigen::Vector3f> line;
  for (int s = 0; s < t.steps(); ++s) {
    line.push_back(to_float(t.point(f, s)));
    means.push_back(figures::to_json(Vec3(t.point(f, s))));
    if (s % 5 == 0) focus.push_back(t.point(f, s));
  }
  if (t.is_output(f))
    for (int s : marked_steps(t.steps(), marks))
      scene.polylines.push_back(polyline(figures::sphere_ellipse(sphere_gaussian(t.point(f, s), t.covariance(f, s)), 1.0),
                                         colour, 2.0f, false, true));
  if (t.steps() > 1) scene.polylines.push_back(polyline(std::move(line), colour, width));
  else scene.markers.push_back(figures::marker(t.point(f, 0), colour, 14.0f));
  return means;
}

void draw_frames(render::Scene& scene, const Drawn& d, int f) {
  for (const DrawnFrame& frame : d.frames) {
    const Vec3 b = frame.b.segment<3>(d.m.point_offset(f));
    scene.markers.push_back(figures::marker(b, frame.colour, 16.0f, render::MarkerShape::square));
    scene.labels.push_back(figures::label(frame.name, b, style::kLabelSize, frame.colour));
  }
}

std::vector<std::string> sphere_notes(const Drawn& d, int marks) {
  std::vector<std::string> notes;
  if (const std::string n = data_note(d); !n.empty()) notes.push_back(n);
  notes.push_back(models_note(d) + ", each a 1 σ ellipse on its tangent plane" +
                  (d.frames.empty() ? "" : "; squares: the frames' origins"));
  if (d.reproduction)
    notes.push_back(reproduction_note(d) + ", its 1 σ tube at " + std::to_string(marks) + " steps");
  if (d.conditioned) notes.push_back(conditioned_note(d) + ", its 1 σ contour");
  return notes;
}

}  // namespace

BuiltPanel sphere_panel(const Drawn& d, const PanelPlan& plan) {
  const int f = plan.factor, at = d.m.point_offset(f);
  render::Scene scene;
  scene.background = figures::palette::white;
  style::add_heading(scene, d.heading(f));
  std::vector<Vec3> focus;
  draw_data(scene, d, at, focus);
  json::Value n;
  n.set("factor", f);
  n.set("kind", "sphere");
  n.set("heading", d.heading(f));
  n.set("components", draw_models(scene, d, f, focus));
  const int marks = d.reproduction ? static_cast<int>(marked_steps(d.reproduction->steps(), d.marks).size()) : 0;
  if (d.reproduction)
    n.set("reproduction_means", draw_track(scene, *d.reproduction, f, d.marks, colours::reproduction, 5.0f, focus));
  if (d.conditioned) n.set("conditioned_mean", draw_track(scene, *d.conditioned, f, 1, colours::conditioned, 3.0f, focus).at(0));
  draw_frames(scene, d, f);
  style::add_notes(scene, sphere_notes(d, marks));
  scene.camera = figures::frame_points(focus);
  return {std::move(scene), std::move(n)};
}

}  // namespace riemlab::show
