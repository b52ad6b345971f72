#include "scenes/figures/figure_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstring>
#include <stdexcept>
#include <string>

#include "scenes/figures/panel.hpp"
#include "render/headless_context.hpp"
#include "render/svg_writer.hpp"

namespace riemlab::figures {

PanelRect panel_rect(int count, int index, int width, int height) {
  const int x0 = width * index / count, x1 = width * (index + 1) / count;
  return {x0, 0, {x1 - x0, height}};
}

int grid_columns(const Figure& figure) {
  const int count = std::max(static_cast<int>(figure.panels.size()), 1);
  return figure.columns > 0 ? std::min(figure.columns, count) : count;
}

int grid_rows(const Figure& figure) {
  const int count = std::max(static_cast<int>(figure.panels.size()), 1);
  return (count + grid_columns(figure) - 1) / grid_columns(figure);
}

PanelRect panel_rect(const Figure& figure, int index, int width, int height) {
  const int columns = grid_columns(figure), rows = grid_rows(figure);
  const int row = index / columns, column = index % columns;
  const int x0 = width * column / columns, x1 = width * (column + 1) / columns;
  const int y0 = height * row / rows, y1 = height * (row + 1) / rows;
  return {x0, y0, {x1 - x0, y1 - y0}};
}

double panel_aspect(const Figure& figure) {
  return figure.aspect * grid_rows(figure) / grid_columns(figure);
}

render::Scene fitted_for(const render::Scene& scene, const render::Viewport& viewport,
                         int image_height, double design_height, double aspect) {
  // 1 where the panel's width fits, to within the pixel a picture's width is rounded to.
  const bool fits = viewport.width >= aspect * viewport.height - 1.0;
  const double narrower = fits ? 1.0 : viewport.aspect() / aspect;
  const float s = static_cast<float>(image_height / design_height * narrower);
  render::Scene out = scene;
  if (narrower < 1.0) {
    render::Camera& c = out.camera;
    const double half = c.fov_deg * std::numbers::pi / 360.0;
    c.fov_deg = 2.0 * std::atan(std::tan(half) / narrower) * 180.0 / std::numbers::pi;
    c.ortho_height /= narrower;
  }
  for (render::Polyline& l : out.polylines)
    if (l.width_unit == render::WidthUnit::pixels) l.width *= s;
  for (render::Marker& m : out.markers) m.size *= s;
  for (render::TangentPlane& p : out.tangent_planes) p.border_width *= s;
  for (render::Frame& f : out.frames) f.width *= s;
  // The drawing, narrower, is centred in the viewport's height: so are labels placed in pixels.
  const float margin = static_cast<float>(0.5 * viewport.height * (1.0 - narrower));
  for (render::Label& l : out.labels) {
    l.size *= s;
    l.offset *= s;
    l.pixel *= s;
    if (!l.anchor_world) l.pixel.y() += margin;
  }
  return out;
}

render::Scene fitted_panel(const Figure& figure, int panel, int width, int height) {
  const PanelRect rect = panel_rect(figure, panel, width, height);
  return fitted_for(figure.panels.at(static_cast<std::size_t>(panel)), rect.viewport, height, figure.design_height,
                    panel_aspect(figure));
}

FigureRenderer::FigureRenderer() : context_(render::make_headless_context()), renderer_(context_->gl()) {}
FigureRenderer::~FigureRenderer() = default;

render::OffscreenTarget& FigureRenderer::target(int width, int height, render::TargetFormat format) {
  const auto key = std::make_tuple(width, height, static_cast<int>(format));
  auto it = targets_.find(key);
  if (it == targets_.end()) {
    render::TargetSpec spec;
    spec.width = width;
    spec.height = height;
    spec.format = format;
    spec.samples = format == render::TargetFormat::rgba8 ? 4 : 1;
    it = targets_.emplace(key, std::make_unique<render::OffscreenTarget>(context_->gl(), spec)).first;
  }
  return *it->second;
}

render::Image FigureRenderer::draw(const Figure& figure, int width, int height) {
  const int count = static_cast<int>(figure.panels.size());
  if (count < 1) throw std::invalid_argument("figure " + figure.name + " has no panels");
  if (width < 16 * grid_columns(figure) || height < 16 * grid_rows(figure))
    throw std::invalid_argument("figure size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is too small for " + figure.name);
  render::Image picture;
  picture.width = width;
  picture.height = height;
  picture.rgba.assign(static_cast<std::size_t>(width) * height * 4, 255);
  for (int i = 0; i < count; ++i) {
    const PanelRect rect = panel_rect(figure, i, width, height);
    render::OffscreenTarget& t =
        target(rect.viewport.width, rect.viewport.height, render::TargetFormat::rgba8);
    t.bind();
    const render::Scene scene = fitted_for(figure.panels[i], rect.viewport, height, figure.design_height);
    renderer_.draw(scene, scene.camera, rect.viewport);
    const render::Image part = t.read_rgba();
    for (int y = 0; y < part.height; ++y)
      std::memcpy(picture.rgba.data() + (static_cast<std::size_t>(rect.y + y) * width + rect.x) * 4,
                  part.rgba.data() + static_cast<std::size_t>(y) * part.width * 4,
                  static_cast<std::size_t>(part.width) * 4);
  }
  return picture;
}

std::string FigureRenderer::draw_svg(const Figure& figure, int width, int height) {
  const int count = static_cast<int>(figure.panels.size());
  render::SvgWriter svg(width, height);
  // The raster under the vectors: each 3-D panel without its labels and colour bar, flat panels
  // blank.
  Figure raster = figure;
  bool any_raster = false;
  for (render::Scene& panel : raster.panels) {
    any_raster = any_raster || !render::is_flat(panel);
    panel = render::raster_part(panel);
  }
  if (any_raster) svg.raster(draw(raster, width, height));
  for (int i = 0; i < count; ++i) {
    const PanelRect rect = panel_rect(figure, i, width, height);
    const render::Scene scene = fitted_for(figure.panels[i], rect.viewport, height, figure.design_height);
    if (rect.y != 0) svg.begin_group(0, rect.y);  // a grid's lower rows
    if (render::is_flat(scene)) {
      if (!any_raster) svg.rectangle(rect.x, 0, rect.viewport.width, rect.viewport.height, scene.background);
      svg.geometry(scene, scene.camera, rect.viewport, rect.x);
    }
    svg.overlay(scene, scene.camera, rect.viewport, rect.x);
    if (rect.y != 0) svg.end_group();
  }
  return svg.str();
}

render::Image FigureRenderer::draw_scene(const render::Scene& scene, int width, int height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("scene size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive");
  render::OffscreenTarget& t = target(width, height, render::TargetFormat::rgba8);
  t.bind();
  renderer_.draw(scene, scene.camera, {width, height});
  return t.read_rgba();
}

json::Value FigureRenderer::renderer_numbers() const {
  const auto text = [this](GLenum what) {
    const auto* s = reinterpret_cast<const char*>(context_->gl().GetString(what));
    return std::string(s != nullptr ? s : "?");
  };
  json::Value out;
  out.set("backend", context_->provider());
  out.set("gl_renderer", text(GL_RENDERER));
  out.set("gl_version", text(GL_VERSION));
  out.set("chosen_by", "RIEMLAB_HEADLESS=osmesa|egl, unset: OSMesa where present, else EGL");
  return out;
}

render::FloatImage FigureRenderer::field_values(const Figure& figure, int panel, int width,
                                                int height) {
  const int count = static_cast<int>(figure.panels.size());
  if (panel < 0 || panel >= count) throw std::out_of_range("no panel " + std::to_string(panel));
  const PanelRect rect = panel_rect(figure, panel, width, height);
  render::OffscreenTarget& t =
      target(rect.viewport.width, rect.viewport.height, render::TargetFormat::r32f);
  t.bind();
  const render::Scene scene = fitted_for(figure.panels[panel], rect.viewport, height, figure.design_height);
  renderer_.draw_field_values(scene, scene.camera, rect.viewport);
  return t.read_float();
}

}  // namespace riemlab::figures
