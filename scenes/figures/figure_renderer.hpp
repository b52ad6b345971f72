// Draws a Figure into one image, headlessly: one offscreen GL context (OSMesa or EGL, chosen at run
// time: render/headless_context.hpp) and one Renderer for the whole run, each panel rendered into its own share of the width (panels side by side, left to right)
// and copied into the picture. Sizes in pixels in the scenes (widths, markers, fonts) are designed
// for an image 1024 pixels high and scaled to the actual height.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "scenes/figures/figure.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/offscreen_target.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"

namespace riemlab::figures {

// Where panel `index` of a figure with `count` panels side by side lies in a width x height
// picture.
struct PanelRect {
  int x = 0;  // left column, pixels
  int y = 0;  // top row, pixels (0 but in a grid's lower rows)
  render::Viewport viewport;
};
PanelRect panel_rect(int count, int index, int width, int height);
// The same for a figure whose panels may fill a grid (Figure::columns).
PanelRect panel_rect(const Figure& figure, int index, int width, int height);
// The grid's rows and columns (one row unless Figure::columns is set).
int grid_columns(const Figure& figure);
int grid_rows(const Figure& figure);

// The width / height a panel of the figure is designed for (Figure::aspect over its grid).
double panel_aspect(const Figure& figure);

// The scene as drawn in `viewport`, part of a picture `image_height` pixels high whose panels are
// designed for `design_height` (Figure::design_height) and `aspect` (panel_aspect): every pixel
// size multiplied by image_height / design_height; and in a viewport narrower than `aspect`, the
// camera's field of view widened so that the viewport shows the panel's whole width, with the
// pixel sizes shrunk as the drawing is (the explorer's view of Fig. 6; scene files describe square
// views).
render::Scene fitted_for(const render::Scene& scene, const render::Viewport& viewport,
                         int image_height, double design_height = 1024.0, double aspect = 1.0);

// Panel `panel` of the figure as drawn in a width x height picture (fitted_for its viewport).
render::Scene fitted_panel(const Figure& figure, int panel, int width, int height);

class FigureRenderer {
 public:
  // Creates the headless context (render::make_headless_context); throws std::runtime_error if
  // no backend can make one, std::invalid_argument for a bad RIEMLAB_HEADLESS.
  FigureRenderer();
  ~FigureRenderer();
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;

  // The whole figure, width x height (each at least 16 pixels).
  render::Image draw(const Figure& figure, int width, int height);

  // The same figure as an SVG document (render/svg_writer.hpp): the flat panels (charts) and every
  // panel's labels and colour bar as vectors, the rest of the 3-D panels as an embedded PNG.
  std::string draw_svg(const Figure& figure, int width, int height);

  // One scene drawn as it is (no scaling), width x height: the pixels `riemlab render` writes
  // for a scene file (the Python module's riemlab.render).
  render::Image draw_scene(const render::Scene& scene, int width, int height);

  // The raw heatmap values of one panel under each pixel of that panel's viewport (NaN off the
  // sphere), for tests of what the colours mean.
  render::FloatImage field_values(const Figure& figure, int panel, int width, int height);

  // What draws: {"backend": "OSMesa" or "EGL surfaceless" ..., "gl_renderer", "gl_version"},
  // for the figures' JSON.
  json::Value renderer_numbers() const;

 private:
  render::OffscreenTarget& target(int width, int height, render::TargetFormat format);

  std::unique_ptr<render::GlContext> context_;
  render::Renderer renderer_;
  std::map<std::tuple<int, int, int>, std::unique_ptr<render::OffscreenTarget>> targets_;
};

}  // namespace riemlab::figures
