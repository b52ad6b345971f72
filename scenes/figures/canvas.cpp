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

std::optional<render::PlotArea> Canvas::chart(const render::Chart& chart, double left, double top,
                                              double right, double bottom, const ChartLayers& layers) {
  const render::ChartLayout layout =
      render::layout_chart(chart, static_cast<float>(left), static_cast<float>(top), static_cast<float>(right),
                           static_cast<float>(bottom));
  for (const render::ChartMark& m : layout.marks) paint(m, layers);
  if (!layout.plot) return std::nullopt;
  const render::PlotArea& plot = *layout.plot;
  for (const render::ChartMark& m : layout.plot_marks)
    if (const std::optional<render::ChartMark> inside = render::clip_to_plot(m, plot)) paint(*inside, layers);
  const Eigen::Vector2d lo(plot.left, plot.top), hi(plot.right, plot.bottom);
  for (const render::ChartLine& l : chart.lines) {
    std::vector<Eigen::Vector2d> run;  // the visible points since the line last left the plot
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      Eigen::Vector2d a = plot.pixel(l.points[i].cast<double>()), b = plot.pixel(l.points[i + 1].cast<double>());
      const bool inside = a.allFinite() && b.allFinite() && render::clip_segment(a, b, lo, hi);
      if (inside && (run.empty() || run.back() != a)) {
        if (run.size() >= 2) line(run, l.color, l.width, layers.data);
        run = {a};
      }
      if (inside) run.push_back(b);
    }
    if (run.size() >= 2) line(run, l.color, l.width, layers.data);
  }
  return plot;
}

void Canvas::paint(const render::ChartMark& m, const ChartLayers& layers) {
  using Stratum = render::ChartMark::Stratum;
  const int layer = m.stratum == Stratum::background ? layers.background
                    : m.stratum == Stratum::grid     ? layers.grid
                    : m.stratum == Stratum::data     ? layers.data
                                                     : layers.ink;
  const Eigen::Vector2d a = m.a.cast<double>(), b = m.b.cast<double>();
  switch (m.kind) {
    case render::ChartMark::Kind::segment: line({a, b}, m.colour, m.width, layer); break;
    case render::ChartMark::Kind::rectangle: rectangle(a.x(), a.y(), b.x(), b.y(), m.colour, layer); break;
    case render::ChartMark::Kind::ring:
      marker(a.x(), a.y(), m.colour, 2.0f * m.radius, render::MarkerShape::ring, layer);
      break;
    case render::ChartMark::Kind::text: text(m.text, a.x(), a.y(), m.size, m.colour, m.align_x, m.align_y); break;
  }
}

double text_width(const std::string& s, double size) {
  return render::layout_text(s, static_cast<float>(size)).width;
}

}  // namespace riemlab::figures
