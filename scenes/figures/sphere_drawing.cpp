#include "scenes/figures/sphere_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace riemlab::figures {

Eigen::Vector3f to_float(const Eigen::Vector3d& x) { return x.cast<float>(); }

Eigen::Vector3d tangent_point(const Eigen::Vector3d& g, const Eigen::Vector2d& v) {
  return g + S2::tangent_basis(g) * v;
}

render::Polyline polyline(std::vector<Eigen::Vector3f> points, const render::Color& color,
                          float width, bool dashed, bool closed) {
  render::Polyline line;
  line.points = std::move(points);
  line.color = color;
  line.width = width;
  line.dashed = dashed;
  line.closed = closed;
  return line;
}

render::Marker marker(const Eigen::Vector3d& at, const render::Color& color, float size,
                      render::MarkerShape shape) {
  render::Marker m;
  m.position = to_float(at);
  m.color = color;
  m.size = size;
  m.shape = shape;
  if (shape == render::MarkerShape::disc) m.outline = palette::black;
  return m;
}

render::Label label(const std::string& text, const Eigen::Vector3d& at, float size,
                    const render::Color& color) {
  render::Label l;
  l.text = text;
  l.anchor_world = to_float(at);
  l.size = size;
  l.color = color;
  l.placement = render::LabelPlacement::automatic;
  return l;
}

render::Label pixel_label(const std::string& text, float x, float y, float size) {
  render::Label l;
  l.text = text;
  l.pixel = Eigen::Vector2f(x, y);
  l.offset = Eigen::Vector2f::Zero();
  l.size = size;
  l.hide_behind_sphere = false;
  return l;
}

render::TangentPlane tangent_plane(const Eigen::Vector3d& g, double half_size) {
  render::TangentPlane p;
  p.center = to_float(g);
  p.basis = S2::tangent_basis(g).cast<float>();
  p.half_size = static_cast<float>(half_size);
  return p;
}

void add_arrow(render::Scene& scene, const Eigen::Vector3d& from, const Eigen::Vector3d& vector,
               const render::Color& color, float width, bool dashed) {
  render::Polyline shaft = polyline({to_float(from), to_float(from + vector)}, color, width, dashed);
  shaft.dash_length = 0.03f;
  shaft.gap_length = 0.02f;
  scene.polylines.push_back(shaft);
  render::Marker tip = marker(from + vector, color, 2.6f * width, render::MarkerShape::diamond);
  scene.markers.push_back(tip);
}

render::FieldTerm field_term(const Gaussian<S2>& g, double constant) {
  render::FieldTerm t;
  t.rotation = S2::rotation_from_origin(g.mean()).cast<float>();
  t.precision = g.precision().cast<float>();
  t.constant = static_cast<float>(constant);
  return t;
}

std::vector<Eigen::Vector3d> fibonacci_sphere(int count) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(1.0 - z * z);
    points.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return points;
}

SphereSamples summarise_samples(std::span<const Eigen::Vector3d> points,
                                std::span<const double> values) {
  SphereSamples s;
  s.count = static_cast<int>(points.size());
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  std::vector<double> kept;
  kept.reserve(values.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double value = values[i];
    if (value == -std::numeric_limits<double>::infinity()) continue;
    kept.push_back(value);
    if (value < s.min) s.min = value;
    if (value > s.max) {
      s.max = value;
      s.argmax = points[i];
    }
  }
  if (!kept.empty()) {
    std::nth_element(kept.begin(), kept.begin() + kept.size() / 2, kept.end());
    s.median = kept[kept.size() / 2];
  }
  return s;
}

}  // namespace riemlab::figures
