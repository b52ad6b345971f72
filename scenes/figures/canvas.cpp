#include "scenes/figures/canvas.hpp"

#include <cmath>

#include "scenes/figures/sphere_drawing.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::figures {

Canvas::Canvas(double width, double height) {
  scene_.background = palette::white;
  scene_.sphere.visible = false;
  render::Camera& c = scene_.camera;
  c.orthographic = true;
  c.azimuth_deg = -90.0;  // looking along +y: right is +x, up is +z
  c.elevation_deg = 0.0;
  c.distance = 4.0;
  c.target = Eigen::Vector3d(0.5 * width / kSize, 0.0, 1.0 - 0.5 * height / kSize);
  c.ortho_height = height / kSize;
}

Eigen::Vector3d Canvas::at(double x, double y, int layer) const {
  return {x / kSize, -layer / kSize, 1.0 - y / kSize};
}

void Canvas::rectangle(double x0, double y0, double x1, double y1, const render::Color& fill,
                       int layer) {
  render::TangentPlane p;
  p.center = to_float(at(0.5 * (x0 + x1), 0.5 * (y0 + y1), layer));
  p.basis.col(0) = Eigen::Vector3f(static_cast<float>(0.5 * std::abs(x1 - x0) / kSize), 0.0f, 0.0f);
  p.basis.col(1) = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(0.5 * std::abs(y1 - y0) / kSize));
  p.half_size = 1.0f;
  p.fill = fill;
  p.border = render::rgba(0, 0, 0, 0);
  scene_.tangent_planes.push_back(p);
}

void Canvas::line(const std::vector<Eigen::Vector2d>& points, const render::Color& colour,
                  float width, int layer, bool dashed, bool closed) {
  std::vector<Eigen::Vector3f> world;
  for (const Eigen::Vector2d& p : points) world.push_back(to_float(at(p.x(), p.y(), layer)));
  render::Polyline l = polyline(std::move(world), colour, width, dashed, closed);
  l.dash_length = static_cast<float>(12.0 / kSize);
  l.gap_length = static_cast<float>(8.0 / kSize);
  scene_.polylines.push_back(std::move(l));
}

void Canvas::marker(double x, double y, const render::Color& colour, float size,
                    render::MarkerShape shape, int layer) {
  render::Marker m = figures::marker(at(x, y, layer), colour, size, shape);
  if (shape != render::MarkerShape::disc) m.outline = render::rgba(0, 0, 0, 0);
  scene_.markers.push_back(m);
}

void Canvas::text(const std::string& s, double x, double y, float size, const render::Color& colour,
                  double align_x, double align_y) {
  render::Label l = label(s, at(x, y), size, colour);
  l.hide_behind_sphere = false;
  l.placement = render::LabelPlacement::fixed;
  // The overlay puts the text's bottom-left corner at anchor + offset (and a line is `size` high).
  l.offset = Eigen::Vector2f(static_cast<float>(-align_x * text_width(s, size)),
                             static_cast<float>((1.0 - align_y) * size));
  scene_.labels.push_back(std::move(l));
}

double text_width(const std::string& s, double size) {
  return render::layout_text(s, static_cast<float>(size)).width;
}

}  // namespace riemlab::figures
