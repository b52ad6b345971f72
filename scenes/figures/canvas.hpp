// A flat 2-D canvas for the charts (Figs. 7, 8b, the convergence table), drawn as world geometry
// so that it scales with the picture like the 3-D figures, and the width of a label's text. A
// render::Chart is painted on it with the overlay's layout (render/chart_layout.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/chart_layout.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

// The canvas layers a chart's marks go to, by what they are drawn over (ChartMark::Stratum).
struct ChartLayers {
  int background = -1, grid = 0, data = 2, ink = 6;
};

// A flat canvas for charts: a panel whose orthographic camera looks at the plane y = 0, in which a
// point of "design pixels" (x to the right, y down, (0, 0) to (1024, 1024) across a square panel)
// is the world point (x / 1024, -layer / 1024, 1 - y / 1024). Everything on it is world
// geometry, so it scales with the picture like the 3-D figures (sizes in pixels are designed for
// 1024, figure_renderer.hpp). Higher layers are nearer the camera and drawn over lower ones.
class Canvas {
 public:
  static constexpr double kSize = 1024.0;

  // A white scene, sphere hidden, the camera described above, for a panel `width` design pixels
  // wide and `height` high (more than 1024 for a chart that grows with its content, whose Figure's
  // design_height is then `height`): its aspect is width / height.
  explicit Canvas(double width = kSize, double height = kSize);
  render::Scene& scene() { return scene_; }
  render::Scene take() { return std::move(scene_); }

  Eigen::Vector3d at(double x, double y, int layer = 0) const;
  void rectangle(double x0, double y0, double x1, double y1, const render::Color& fill, int layer = 0);
  void line(const std::vector<Eigen::Vector2d>& points, const render::Color& colour, float width,
            int layer = 1, bool dashed = false, bool closed = false);
  void marker(double x, double y, const render::Color& colour, float size,
              render::MarkerShape shape = render::MarkerShape::disc, int layer = 2);
  // `chart`'s axes, boxes and lines laid out on the plot rectangle [left, right] x [top, bottom]
  // (design pixels) by render::layout_chart, as the overlay lays out a scene's chart; its boxes
  // and lines clipped to the plot. Returns the plot's data -> pixel map, for what a figure draws
  // in it besides; nothing if the chart has no plot (its ranges cannot be drawn).
  std::optional<render::PlotArea> chart(const render::Chart& chart, double left, double top, double right,
                                        double bottom, const ChartLayers& layers = {});

  // Text of `size` pixels whose box is placed so that the point (align_x, align_y) of it (0: left
  // or top, 1: right or bottom) is at (x, y).
  void text(const std::string& text, double x, double y, float size, const render::Color& colour,
            double align_x = 0.0, double align_y = 0.5);

 private:
  void paint(const render::ChartMark& mark, const ChartLayers& layers);

  render::Scene scene_;
};

// The width, in pixels, of a label's text (markup included: sub- and superscripts) set at
// `size` pixels in the overlay's font, as the overlay draws it (render/text_metrics.hpp).
double text_width(const std::string& text, double size);

}  // namespace riemlab::figures
