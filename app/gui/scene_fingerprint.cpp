#include "app/gui/scene_fingerprint.hpp"

#include <cstring>
#include <string>
#include <type_traits>

namespace riemlab::gui {
namespace {

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  template <class T>
    requires std::is_arithmetic_v<T> || std::is_enum_v<T>
  void add(T x) {
    bytes(&x, sizeof x);
  }
  template <class Derived>
  void add(const Eigen::DenseBase<Derived>& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) add(m(i, j));
  }
  void add(const std::string& s) {
    add(s.size());
    bytes(s.data(), s.size());
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace

std::uint64_t scene_fingerprint(const render::Scene& s) {
  Fnv1a h;
  h.add(s.background);
  const render::Camera& c = s.camera;
  h.add(c.azimuth_deg);
  h.add(c.elevation_deg);
  h.add(c.distance);
  h.add(c.target);
  h.add(c.fov_deg);
  h.add(c.orthographic);
  h.add(c.ortho_height);
  h.add(s.sphere.visible);
  h.add(s.sphere.color);
  h.add(s.sphere.heatmap.has_value());
  if (const auto& m = s.sphere.heatmap) {
    h.add(m->field.combine);
    h.add(m->field.terms.size());
    for (const render::FieldTerm& t : m->field.terms) {
      h.add(t.rotation);
      h.add(t.precision);
      h.add(t.constant);
    }
    h.add(m->colormap);
    h.add(m->low);
    h.add(m->high);
    h.add(m->colorbar);
    h.add(m->colorbar_label);
    h.add(m->contour_levels);
    h.add(m->contour_color);
    h.add(m->contour_width);
  }
  h.add(s.polylines.size());
  for (const render::Polyline& l : s.polylines) {
    h.add(l.points.size());
    for (const Eigen::Vector3f& p : l.points) h.add(p);
    h.add(l.color);
    h.add(l.width);
    h.add(l.width_unit);
    h.add(l.closed);
    h.add(l.dashed);
    h.add(l.dash_length);
    h.add(l.gap_length);
  }
  h.add(s.markers.size());
  for (const render::Marker& m : s.markers) {
    h.add(m.position);
    h.add(m.color);
    h.add(m.size);
    h.add(m.shape);
    h.add(m.outline);
  }
  h.add(s.tangent_planes.size());
  for (const render::TangentPlane& p : s.tangent_planes) {
    h.add(p.center);
    h.add(p.basis);
    h.add(p.half_size);
    h.add(p.fill);
    h.add(p.border);
    h.add(p.border_width);
  }
  h.add(s.frames.size());
  for (const render::Frame& f : s.frames) {
    h.add(f.origin);
    h.add(f.axes);
    h.add(f.width);
    for (const render::Color& col : f.colors) h.add(col);
  }
  h.add(s.ellipsoids.size());
  for (const render::Ellipsoid& e : s.ellipsoids) {
    h.add(e.center);
    h.add(e.transform);
    h.add(e.color);
  }
  h.add(s.labels.size());
  for (const render::Label& l : s.labels) {
    h.add(l.text);
    h.add(l.anchor_world.has_value());
    if (l.anchor_world) h.add(*l.anchor_world);
    h.add(l.pixel);
    h.add(l.offset);
    h.add(l.color);
    h.add(l.size);
    h.add(l.hide_behind_sphere);
  }
  // Charts (not in the explorer's scenes today): their frame and contents' sizes.
  h.add(s.charts.size());
  for (const render::Chart& ch : s.charts) {
    h.add(ch.origin);
    h.add(ch.size);
    h.add(ch.title);
    h.add(ch.lines.size());
    for (const render::ChartLine& line : ch.lines)
      for (const Eigen::Vector2f& p : line.points) h.add(p);
    h.add(ch.boxes.size());
    h.add(ch.matrix.has_value());
    if (ch.matrix)
      for (float v : ch.matrix->values) h.add(v);
  }
  return h.value();
}

}  // namespace riemlab::gui
