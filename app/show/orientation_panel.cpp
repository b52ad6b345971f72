// An S^3 factor of a show figure, drawn as Fig. 8a draws the hands' orientations: frames (x_1
// red, x_2 green, x_3 blue) at each component's mean with, at each axis tip, the 1 σ ellipse of
// that tip's covariance induced by the orientation's covariance (axis_tip_covariance,
// engine/bimanual/figure_data.hpp), and the reproduction as frames along its path. The frames
// stand at the points of the R^3 factor beside this one (a pose), or, without one, along a strip
// ordered by the input.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "app/show/show_drawn.hpp"
#include "app/show/show_notes.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::show {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using figures::to_float;
namespace style = figures::style;

constexpr std::size_t kMaxLabelledComponents = 12;
constexpr std::size_t kMaxGhostDemonstrations = 20;
constexpr double kComponentRow = -0.32;  // a strip's second row (world units; the strip is 1 wide)

// Where a frame stands: at the position factor's point of a joint point, or on the strip at its
// input value.
struct Placement {
  int position = -1;     // the R^3 factor's point offset, or -1 for the strip
  double low = 0.0, high = 1.0;  // the strip's input range
  double length = 0.07;  // of the frames' axes
  Vec3 at(const Eigen::VectorXd& joint, double input, double row = 0.0) const {
    if (position >= 0) return joint.segment<3>(position);
    return {(input - low) / (high - low), 0.0, row};
  }
};

Mat3 rotation(const Eigen::VectorXd& q) { return bimanual::rotation_matrix(Eigen::Vector4d(q)); }

// The 1 σ ellipse of a (rank 2) 3 x 3 tip covariance about `centre`, each semi-axis at least
// `least` (a flat one would read as a line).
std::vector<Eigen::Vector3f> tip_ellipse(const Vec3& centre, const Mat3& covariance, double least) {
  const SymmetricEigen<3> e = symmetric_eigen<3>(covariance);
  const Vec3 a = std::max(std::sqrt(std::max(e.values[2], 0.0)), least) * e.vectors.col(2);
  const Vec3 b = std::max(std::sqrt(std::max(e.values[1], 0.0)), least) * e.vectors.col(1);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 40; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 40;
    points.push_back(to_float(centre + std::cos(t) * a + std::sin(t) * b));
  }
  return points;
}

// A frame of orientation q at `origin`, with its tips' ellipses for the orientation's covariance
// `sigma` (tangent at q), in the axes' colours.
json::Value draw_frame(render::Scene& scene, const Vec3& origin, const Eigen::VectorXd& q, const Mat3* sigma,
                       double length, float width, float tip_width, const render::Color* tint = nullptr) {
  render::Frame frame;
  frame.origin = to_float(origin);
  frame.axes = (rotation(q) * length).cast<float>();
  frame.width = width;
  if (tint) frame.colors = {*tint, *tint, *tint};
  scene.frames.push_back(frame);
  json::Value v;
  v.set("origin", figures::to_json(origin));
  v.set("axes", figures::to_json(Mat3(rotation(q) * length)));
  if (!sigma) return v;
  json::Value tips = json::Value::Array{};
  for (int k = 0; k < 3; ++k) {
    const Vec3 tip = origin + length * rotation(q).col(k);
    const Mat3 c = bimanual::axis_tip_covariance(Eigen::Vector4d(q), *sigma, k, length);
    scene.polylines.push_back(figures::polyline(tip_ellipse(tip, c, 0.03 * length), frame.colors[k], tip_width, false, true));
    tips.push_back(figures::to_json(c));
  }
  v.set("tip_covariances", std::move(tips));
  return v;
}

Placement placement(const Drawn& d, const PanelPlan& plan) {
  Placement p;
  if (plan.position_factor < 0) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const DrawnDemo& demo : d.demos)
      for (double v : demo.axis_values) low = std::min(low, v), high = std::max(high, v);
    if (d.reproduction)
      for (double v : d.reproduction->axis_values) low = std::min(low, v), high = std::max(high, v);
    if (d.layout.axis >= 0)
      for (const DrawnModel& m : d.models)
        for (const Gaussian<Manifold>& g : m.gmm.components()) {
          low = std::min(low, g.mean()[d.m.point_offset(d.layout.axis)]);
          high = std::max(high, g.mean()[d.m.point_offset(d.layout.axis)]);
        }
    p.low = std::isfinite(low) ? low : 0.0;
    p.high = high > p.low ? high : p.low + 1.0;
    return p;
  }
  p.position = d.m.point_offset(plan.position_factor);
  Eigen::AlignedBox3d box;
  for (const DrawnDemo& demo : d.demos)
    for (Eigen::Index s = 0; s < demo.points.cols(); ++s) box.extend(Vec3(demo.points.block<3, 1>(p.position, s)));
  for (const DrawnModel& m : d.models)
    for (const Gaussian<Manifold>& g : m.gmm.components()) box.extend(Vec3(g.mean().segment<3>(p.position)));
  if (d.reproduction)
    for (int s = 0; s < d.reproduction->steps(); ++s) box.extend(Vec3(d.reproduction->joint.block<3, 1>(p.position, s)));
  p.length = 0.12 * std::max(box.isEmpty() ? 1.0 : box.sizes().maxCoeff(), 1e-6);
  return p;
}

// Data: a pose's positions as paths; on a strip, the demonstrations' orientations as thin gray
// frames at the reproduction's marked steps (each demonstration's sample nearest in input).
void draw_data(render::Scene& scene, const Drawn& d, const Placement& p, int at) {
  if (p.position >= 0) {
    for (const DrawnDemo& demo : d.demos) {
      std::vector<Eigen::Vector3f> line;
      for (Eigen::Index s = 0; s < demo.points.cols(); ++s) line.push_back(to_float(demo.points.block<3, 1>(p.position, s)));
      render::Color c = demo.colour;
      c.w() = std::min(c.w(), 0.6f);
      scene.polylines.push_back(figures::polyline(std::move(line), c, 1.5f));
    }
    return;
  }
  if (!d.reproduction) return;
  const std::size_t ghosts = std::min(d.demos.size(), kMaxGhostDemonstrations);
  for (int step : marked_steps(d.reproduction->steps(), std::min(d.marks, 9))) {
    const double v = d.reproduction->axis_values[static_cast<std::size_t>(step)];
    for (std::size_t i = 0; i < ghosts; ++i) {
      const DrawnDemo& demo = d.demos[i];
      std::size_t best = 0;
      for (std::size_t s = 0; s < demo.axis_values.size(); ++s)
        if (std::abs(demo.axis_values[s] - v) < std::abs(demo.axis_values[best] - v)) best = s;
      const Eigen::VectorXd q = demo.points.block<4, 1>(at, static_cast<Eigen::Index>(best));
      render::Color gray = demo.colour;
      gray.w() = 0.5f;
      draw_frame(scene, p.at(Eigen::VectorXd(), v) + Vec3(0.0, 0.02, 0.0), q, nullptr, p.length, 1.5f, 0.0f, &gray);
    }
  }
}

json::Value draw_models(render::Scene& scene, const Drawn& d, const PanelPlan& plan, const Placement& p) {
  const int f = plan.factor, at = d.m.point_offset(f), tangent = d.m.tangent_offset(f);
  std::size_t count = 0;
  for (const DrawnModel& m : d.models) count += m.gmm.size();
  json::Value out = json::Value::Array{};
  for (const DrawnModel& m : d.models)
    for (std::size_t k = 0; k < m.gmm.size(); ++k) {
      const Gaussian<Manifold>& g = m.gmm.component(k);
      const double input = d.layout.axis >= 0 ? g.mean()[d.m.point_offset(d.layout.axis)]
                                              : p.low + (p.high - p.low) * (k + 0.5) / static_cast<double>(m.gmm.size());
      const Vec3 origin = p.at(g.mean(), input, kComponentRow);
      const Mat3 sigma = g.covariance().block<3, 3>(tangent, tangent);
      json::Value v = draw_frame(scene, origin, g.mean().segment<4>(at), &sigma, p.length, 5.0f, 3.0f);
      if (p.position >= 0 && count <= 50) {
        const int pt = d.m.tangent_offset(plan.position_factor);
        const SymmetricEigen<3> e = symmetric_eigen<3>(Mat3(g.covariance().block<3, 3>(pt, pt)));
        render::Ellipsoid ellipsoid;
        ellipsoid.center = to_float(origin);
        ellipsoid.transform = (e.vectors * e.values.cwiseMax(0.0).cwiseSqrt().asDiagonal() * e.vectors.transpose()).cast<float>();
        ellipsoid.color = render::rgba(0.55f, 0.55f, 0.58f, 0.25f);
        scene.ellipsoids.push_back(ellipsoid);
      }
      scene.markers.push_back(figures::marker(origin, m.colour, 10.0f));
      if (count <= kMaxLabelledComponents && m.name.empty())
        scene.labels.push_back(figures::label("μ_{" + std::to_string(k + 1) + "}", origin, style::kLabelSize, m.colour));
      v.set("frame", m.name);
      out.push_back(std::move(v));
    }
  return out;
}

// The reproduction: its path (a pose's positions, or the strip's line) and frames at its marked
// steps with the tips' ellipses of its covariance; one step (the explorer's conditioned point)
// as one bold frame.
json::Value draw_track(render::Scene& scene, const Drawn& d, const Track& t, const PanelPlan& plan, const Placement& p,
                       bool conditioned) {
  const int f = plan.factor;
  const render::Color colour = conditioned ? colours::conditioned : colours::reproduction;
  std::vector<Eigen::Vector3f> line;
  for (int s = 0; s < t.steps(); ++s) line.push_back(to_float(p.at(t.joint.col(s), t.axis_values[static_cast<std::size_t>(s)])));
  if (t.steps() > 1) scene.polylines.push_back(figures::polyline(std::move(line), colour, 4.0f));
  json::Value frames = json::Value::Array{};
  for (int s : conditioned ? std::vector<int>{0} : marked_steps(t.steps(), p.position >= 0 ? std::min(d.marks, 8) : std::min(d.marks, 9))) {
    // On a strip the conditioned frame stands a little in front of the reproduction's.
    const Vec3 origin = p.at(t.joint.col(s), t.axis_values[static_cast<std::size_t>(s)]) +
                        (conditioned && p.position < 0 ? Vec3(0.0, -0.05, 0.0) : Vec3::Zero());
    const Mat3 sigma = t.is_output(f) ? Mat3(t.covariance(f, s)) : Mat3::Zero();
    json::Value v = draw_frame(scene, origin, t.point(f, s), t.is_output(f) ? &sigma : nullptr, p.length,
                               conditioned ? 6.0f : 3.0f, conditioned ? 3.0f : 1.5f);
    scene.markers.push_back(figures::marker(origin, colour, conditioned ? 12.0f : 7.0f));
    v.set("step", s);
    v.set("input", t.axis_values[static_cast<std::size_t>(s)]);
    frames.push_back(std::move(v));
  }
  return frames;
}

void draw_frames(render::Scene& scene, const Drawn& d, const Placement& p) {
  if (p.position < 0) return;
  for (const DrawnFrame& frame : d.frames) {
    const Vec3 b = frame.b.segment<3>(p.position);
    scene.markers.push_back(figures::marker(b, frame.colour, 16.0f, render::MarkerShape::square));
    scene.labels.push_back(figures::label(frame.name, b, style::kLabelSize, frame.colour));
  }
}

render::Camera camera_for(const Drawn& d, const Placement& p, const render::Scene& scene) {
  render::Camera c;
  c.fov_deg = 30.0;
  if (p.position < 0) {
    c.azimuth_deg = -90.0;  // looking along +y: the strip's input runs to the right
    c.elevation_deg = 14.0;
    c.distance = 5.0;
    c.target = Vec3(0.5, 0.0, 0.5 * kComponentRow);
    return c;
  }
  Eigen::AlignedBox3d box;
  for (const render::Frame& f : scene.frames) box.extend(f.origin.cast<double>());
  for (const render::Polyline& l : scene.polylines)
    for (const Eigen::Vector3f& x : l.points) box.extend(x.cast<double>());
  (void)d;
  c.azimuth_deg = -60.0;
  c.elevation_deg = 24.0;
  c.target = box.isEmpty() ? Vec3(Vec3::Zero()) : Vec3(box.center());
  c.distance = 4.0 * std::max(box.isEmpty() ? 1.0 : box.sizes().maxCoeff(), 1e-3);
  return c;
}

std::vector<std::string> orientation_notes(const Drawn& d, const PanelPlan& plan, const Placement& p) {
  std::vector<std::string> notes;
  const std::string where = p.position >= 0 ? "at the points of factor " + std::to_string(plan.position_factor) + " (ℝ³)"
                                            : "along " + d.axis_name + ", left to right";
  notes.push_back("frames (x_1 red, x_2 green, x_3 blue) " + where + "; at their axes' tips the 1 σ ellipses of "
                  "the tips induced by the orientation's covariance");
  if (const std::string n = data_note(d); !n.empty())
    notes.push_back(d.local_view || d.data_hidden ? n : n + (p.position >= 0 ? "' paths" : "' orientations (thin) at the marked steps"));
  notes.push_back(models_note(d) + ": frames at their means (discs)" +
                  (p.position >= 0 ? ", gray ellipsoids 1 σ of the positions" : ", in the lower row") +
                  (d.frames.empty() || p.position < 0 ? "" : "; squares: the frames' origins"));
  if (d.reproduction) notes.push_back(reproduction_note(d) + ", its frames along its path");
  if (d.conditioned) notes.push_back(conditioned_note(d) + ", the bold frame");
  return notes;
}

}  // namespace

BuiltPanel orientation_panel(const Drawn& d, const PanelPlan& plan) {
  const int f = plan.factor;
  const Placement p = placement(d, plan);
  render::Scene scene;
  scene.background = figures::palette::white;
  scene.sphere.visible = false;
  style::add_heading(scene, d.heading(f));
  style::add_notes(scene, orientation_notes(d, plan, p));
  draw_data(scene, d, p, d.m.point_offset(f));
  json::Value n;
  n.set("factor", f);
  n.set("kind", "orientation");
  n.set("heading", d.heading(f));
  n.set("position_factor", plan.position_factor);
  n.set("axis_length", p.length);
  n.set("components", draw_models(scene, d, plan, p));
  if (d.reproduction) n.set("reproduction_frames", draw_track(scene, d, *d.reproduction, plan, p, false));
  if (d.conditioned) n.set("conditioned_frame", draw_track(scene, d, *d.conditioned, plan, p, true).at(0));
  draw_frames(scene, d, p);
  scene.camera = camera_for(d, p, scene);
  return {std::move(scene), std::move(n)};
}

}  // namespace riemlab::show
