// Scenes written as SVG, for papers and slides. What can be drawn exactly in 2-D is written as
// vector graphics: a flat scene's geometry (no sphere, no ellipsoid: the charts of Figs. 7, 8b,
// whose primitives are painted back to front by their depth), and every scene's labels (as the
// overlay lays them out, label_layout.hpp: text in DejaVu Sans, sub- and superscripts as smaller
// runs) and the heatmap's colour bar. What needs the depth test or per-pixel shading (the sphere
// and its heatmap, curves and markers hidden behind it, ellipsoids) is embedded as a PNG image
// drawn by the renderer, under the vector parts.
#pragma once

#include <string>

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace riemlab::render {

// Whether every primitive of the scene can be written as vector graphics.
bool is_flat(const Scene& scene);

// The scene without what the SVG writes as vectors on top of the raster: labels and colour bar
// removed; for a flat scene, everything but its background.
Scene raster_part(const Scene& scene);

class SvgWriter {
 public:
  SvgWriter(int width, int height);

  // A filled rectangle (a background).
  void rectangle(int x, int y, int width, int height, const Color& fill);
  // A picture under everything, at (x, y), its pixels the SVG's units.
  void raster(const Image& image, int x = 0, int y = 0);
  // A flat scene's geometry (is_flat), drawn in `viewport` placed at x_offset.
  void geometry(const Scene& scene, const Camera& camera, const Viewport& viewport, int x_offset);
  // A scene's labels and colour bar, drawn in `viewport` placed at x_offset.
  void overlay(const Scene& scene, const Camera& camera, const Viewport& viewport, int x_offset);

  // What follows, until end_group(), moved by (x, y) (a panel of a grid's lower row).
  void begin_group(int x, int y);
  void end_group();

  // The whole document.
  std::string str() const;

 private:
  int width_, height_;
  std::string body_;
};

// Base64 of bytes (RFC 4648, with padding), for embedded images.
std::string base64(const std::string& bytes);

}  // namespace riemlab::render
