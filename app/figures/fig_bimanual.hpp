// What the bimanual figures (Sec. IV: Figs. 6, 7, 8a, 8b) share: reading the demonstrations a
// scene file names, fitting the pose Gaussian, a flat 2-D canvas for the charts (Figs. 7, 8b), and
// the boxplot figure itself, which `riemlab crossval --boxplot` draws from its own results.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/figures/figure.hpp"
#include "engine/bimanual/bimanual.hpp"
#include "engine/bimanual/crossval.hpp"
#include "engine/gaussian/gaussian.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

struct BimanualData {
  std::string path;  // the file read (absolute or as given)
  std::vector<bimanual::Demonstration> demonstrations;
};

// The demonstrations of parameters["data"]: a CSV path (docs/bimanual.md), relative to the source
// tree's root unless absolute; without it, the bundled assets/bimanual/pouring.csv. Throws
// json::TypeError naming "parameters.data" and the path for a missing or malformed file.
BimanualData read_bimanual_data(const json::Value& parameters);

// The MLE Gaussian on B = R^3 x S^3 x R^3 x S^3 (eq. 7) of every pose of the demonstrations
// except the one with id `excluded` (-1: none). Throws DataError if nothing is left.
Gaussian<bimanual::Bimanual> fit_bimanual_model(const std::vector<bimanual::Demonstration>& demos,
                                                int excluded = -1);

// Fig. 7 drawn from a cross-validation already run on the data at `data_path`.
Figure boxplot_figure(const json::Value& config, const bimanual::CrossvalResult& result,
                      const std::string& data_path);

// A flat canvas for charts: a panel whose orthographic camera looks at the plane y = 0, in which a
// point of "design pixels" (x to the right, y down, (0, 0) to (1024, 1024) across a square panel)
// is the world point (x / 1024, -layer / 1024, 1 - y / 1024). Everything on it is world
// geometry, so it scales with the picture like the 3-D figures (sizes in pixels are designed for
// 1024, figure_renderer.hpp). Higher layers are nearer the camera and drawn over lower ones.
class Canvas {
 public:
  static constexpr double kSize = 1024.0;

  Canvas();  // a white scene, sphere hidden, the camera described above
  render::Scene& scene() { return scene_; }
  render::Scene take() { return std::move(scene_); }

  Eigen::Vector3d at(double x, double y, int layer = 0) const;
  void rectangle(double x0, double y0, double x1, double y1, const render::Color& fill, int layer = 0);
  void line(const std::vector<Eigen::Vector2d>& points, const render::Color& colour, float width,
            int layer = 1, bool dashed = false, bool closed = false);
  void marker(double x, double y, const render::Color& colour, float size,
              render::MarkerShape shape = render::MarkerShape::disc, int layer = 2);
  // Text of `size` pixels whose box is placed so that the point (align_x, align_y) of it (0: left
  // or top, 1: right or bottom) is at (x, y). The width is estimated from the font's advances.
  void text(const std::string& text, double x, double y, float size, const render::Color& colour,
            double align_x = 0.0, double align_y = 0.5);

 private:
  render::Scene scene_;
};

// The estimated width, in pixels, of text set at `size` in the overlay's font (DejaVu Sans).
double text_width(const std::string& text, double size);

}  // namespace riemlab::figures
