#include "render/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "render/colorbar_layout.hpp"
#include "render/colormap.hpp"
#include "render/label_layout.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {
namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string colour(const Color& c) {
  char b[16];
  const auto byte = [](float x) { return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return b;
}

std::string opacity(const char* attribute, const Color& c) {
  return c[3] < 0.999f ? std::string(" ") + attribute + "=\"" + number(c[3]) + "\"" : std::string();
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Pixels per world unit at a point (for world-unit widths and dash lengths).
double pixels_per_unit(const Camera& camera, const Viewport& viewport, const Eigen::Vector3d& at) {
  if (camera.orthographic) return viewport.height / camera.ortho_height;
  const double depth = std::max((at - camera.eye()).dot(camera.forward()), 1e-6);
  return viewport.height / (2.0 * depth * std::tan(camera.fov_deg * std::numbers::pi / 360.0));
}

}  // namespace

bool is_flat(const Scene& scene) {
  return !scene.sphere.visible && scene.ellipsoids.empty() && scene.charts.empty();
}

Scene raster_part(const Scene& scene) {
  Scene out;
  out.background = scene.background;
  out.camera = scene.camera;
  out.sphere.visible = false;
  if (is_flat(scene)) return out;
  out = scene;
  out.labels.clear();
  if (out.sphere.heatmap) out.sphere.heatmap->colorbar = false;
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

SvgWriter::SvgWriter(int width, int height) : width_(width), height_(height) {}

void SvgWriter::rectangle(int x, int y, int width, int height, const Color& fill) {
  body_ += "<rect x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" width=\"" + std::to_string(width) +
           "\" height=\"" + std::to_string(height) + "\" fill=\"" + colour(fill) + "\"/>\n";
}

void SvgWriter::raster(const Image& image, int x, int y) {
  const std::vector<std::uint8_t> png = encode_png(image);
  body_ += "<image x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" width=\"" +
           std::to_string(image.width) + "\" height=\"" + std::to_string(image.height) +
           "\" href=\"data:image/png;base64," +
           base64(std::string(reinterpret_cast<const char*>(png.data()), png.size())) + "\"/>\n";
}

namespace {

// A primitive as SVG text with its depth along the view (painted back to front).
struct Item {
  double depth;
  int order;
  std::string svg;
};

// Where the camera puts a world point: its pixel (shifted by the panel's offset) and its depth.
struct Projection {
  const Camera& camera;
  const Viewport& viewport;
  int x_offset;
  Eigen::Vector3d eye = camera.eye(), forward = camera.forward();

  double depth_of(const Eigen::Vector3d& p) const {
    return camera.orthographic ? (p - camera.target).dot(forward) : (p - eye).dot(forward);
  }
  std::optional<Eigen::Vector2d> pixel(const Eigen::Vector3d& p) const {
    auto q = camera.project(p, viewport);
    if (q) q->x() += x_offset;
    return q;
  }
};

std::optional<Item> plane_svg(const TangentPlane& plane, const Projection& at) {
  const Eigen::Vector3f u = plane.basis.col(0) * plane.half_size, v = plane.basis.col(1) * plane.half_size;
  std::string points;
  double depth = 0.0;
  const Eigen::Vector3f corners[4] = {plane.center - u - v, plane.center + u - v, plane.center + u + v,
                                      plane.center - u + v};
  for (const Eigen::Vector3f& c : corners) {
    const auto q = at.pixel(c.cast<double>());
    if (!q) return std::nullopt;
    points += number(q->x()) + "," + number(q->y()) + " ";
    depth += 0.25 * at.depth_of(c.cast<double>());
  }
  std::string s = "<polygon points=\"" + points + "\" fill=\"" + colour(plane.fill) + "\"" + opacity("fill-opacity", plane.fill);
  if (plane.border.w() > 0.0f)
    s += " stroke=\"" + colour(plane.border) + "\"" + opacity("stroke-opacity", plane.border) + " stroke-width=\"" +
         number(plane.border_width) + "\"";
  return Item{depth, 0, s + "/>\n"};
}

Item polyline_svg(const Polyline& line, const Projection& at) {
  std::string points;
  double depth = 0.0;
  for (const Eigen::Vector3f& p : line.points) {
    const auto q = at.pixel(p.cast<double>());
    if (!q) continue;
    points += number(q->x()) + "," + number(q->y()) + " ";
    depth += at.depth_of(p.cast<double>()) / static_cast<double>(line.points.size());
  }
  const double scale = pixels_per_unit(at.camera, at.viewport, line.points.front().cast<double>());
  const double width = line.width_unit == WidthUnit::world ? line.width * scale : line.width;
  std::string s = std::string(line.closed ? "<polygon" : "<polyline") + " points=\"" + points +
                  "\" fill=\"none\" stroke=\"" + colour(line.color) + "\"" + opacity("stroke-opacity", line.color) +
                  " stroke-width=\"" + number(width) + "\" stroke-linejoin=\"round\" stroke-linecap=\"butt\"";
  if (line.dashed)
    s += " stroke-dasharray=\"" + number(line.dash_length * scale) + " " + number(line.gap_length * scale) + "\"";
  return Item{depth, 0, s + "/>\n"};
}

std::string marker_svg(const Marker& m, const Eigen::Vector2d& q) {
  const double r = 0.5 * m.size, border = std::max(1.0, 0.15 * r);
  const std::string x = number(q.x()), y = number(q.y());
  const bool outlined = m.outline.w() > 0.0f;
  const std::string stroke = outlined ? " stroke=\"" + colour(m.outline) + "\" stroke-width=\"" + number(border) + "\"" : "";
  const auto polygon = [&](double radius, int sides, double phase) {
    std::string p = "<polygon points=\"";
    for (int k = 0; k < sides; ++k) {
      const double a = phase + 2.0 * std::numbers::pi * k / sides;
      p += number(q.x() + radius * std::cos(a)) + "," + number(q.y() + radius * std::sin(a)) + " ";
    }
    return p + "\" fill=\"" + colour(m.color) + "\"" + opacity("fill-opacity", m.color) + stroke + "/>\n";
  };
  std::string s;
  switch (m.shape) {
    case MarkerShape::disc:
      s = "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + number(r + (outlined ? 0.5 * border : 0.0)) +
          "\" fill=\"" + colour(m.color) + "\"" + opacity("fill-opacity", m.color) + stroke + "/>\n";
      break;
    case MarkerShape::square: s = polygon(r * std::numbers::sqrt2, 4, std::numbers::pi / 4); break;
    case MarkerShape::diamond: s = polygon(r, 4, 0.0); break;
    case MarkerShape::cross: {
      const double w = 2.0 * std::max(1.0, 0.18 * r), d = r / std::numbers::sqrt2;
      for (double sign : {1.0, -1.0})
        s += "<line x1=\"" + number(q.x() - d) + "\" y1=\"" + number(q.y() - sign * d) + "\" x2=\"" +
             number(q.x() + d) + "\" y2=\"" + number(q.y() + sign * d) + "\" stroke=\"" + colour(m.color) +
             "\" stroke-width=\"" + number(w) + "\"/>\n";
      break;
    }
    case MarkerShape::ring:
      s = "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"" + number(0.775 * r) + "\" fill=\"none\" stroke=\"" +
          colour(m.color) + "\" stroke-width=\"" + number(0.45 * r) + "\"/>\n";
      break;
  }
  return s;
}

}  // namespace

void SvgWriter::geometry(const Scene& scene, const Camera& camera, const Viewport& viewport, int x_offset) {
  // Every primitive as SVG text with its depth; painted back to front (stable for equal depths,
  // planes before lines before frames before markers, as the renderer draws them).
  std::vector<Item> items;
  const Projection at{camera, viewport, x_offset};
  int order = 0;
  const auto add = [&](Item item) {
    item.order = order++;
    items.push_back(std::move(item));
  };
  for (const TangentPlane& plane : scene.tangent_planes)
    if (std::optional<Item> item = plane_svg(plane, at)) add(std::move(*item));
  for (const Polyline& line : scene.polylines)
    if (line.points.size() >= 2) add(polyline_svg(line, at));
  for (const Frame& f : scene.frames) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = f.origin.cast<double>(), b = (f.origin + f.axes.col(k)).cast<double>();
      const auto pa = at.pixel(a), pb = at.pixel(b);
      if (!pa || !pb) continue;
      add({0.5 * (at.depth_of(a) + at.depth_of(b)), 0,
           "<line x1=\"" + number(pa->x()) + "\" y1=\"" + number(pa->y()) + "\" x2=\"" + number(pb->x()) +
               "\" y2=\"" + number(pb->y()) + "\" stroke=\"" + colour(f.colors[static_cast<std::size_t>(k)]) +
               "\" stroke-width=\"" + number(f.width) + "\"/>\n"});
    }
  }
  for (const Marker& m : scene.markers) {
    const auto q = at.pixel(m.position.cast<double>());
    if (!q || m.size <= 0.0f) continue;
    add({at.depth_of(m.position.cast<double>()), 0, marker_svg(m, *q)});
  }
  // Far first: the largest depth along the view direction.
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth > b.depth + 1e-9; });
  for (const Item& item : items) body_ += item.svg;
}

void SvgWriter::overlay(const Scene& scene, const Camera& camera, const Viewport& viewport, int x_offset) {
  const TextMetrics& metrics = TextMetrics::overlay();
  const std::string font = " font-family=\"DejaVu Sans, Verdana, sans-serif\"";
  const auto text = [&](const std::string& s, double x, double y_top, double size, const Color& c,
                        const char* anchor = "start", const Color& halo = rgba(1, 1, 1, 0)) {
    const std::string outline =
        halo.w() > 0.0f ? " stroke=\"" + colour(halo) + "\" stroke-width=\"" + number(std::max(2.0, 0.14 * size)) +
                              "\" stroke-linejoin=\"round\" paint-order=\"stroke\""
                        : std::string();
    body_ += "<text xml:space=\"preserve\" x=\"" + number(x) + "\" y=\"" + number(y_top + metrics.baseline(static_cast<float>(size))) +
             "\" font-size=\"" + number(metrics.em(static_cast<float>(size))) + "\"" + font + " fill=\"" + colour(c) + "\"" + opacity("fill-opacity", c) +
             outline +
             (std::string(anchor) != "start" ? std::string(" text-anchor=\"") + anchor + "\"" : std::string()) + ">" +
             escaped(s) + "</text>\n";
  };
  // The colour bar (colorbar_layout.hpp, as the overlay draws it), each strip in its mid colour.
  if (const std::optional<ColorbarLayout> c = colorbar_layout(scene, viewport, metrics)) {
    const Heatmap& h = *scene.sphere.heatmap;
    const float fs = c->font, bar_w = c->x1 - c->x0;
    const float x0 = x_offset + c->x0, x1 = x_offset + c->x1;
    for (const ColorbarStrip& s : c->strips) {
      const Eigen::Vector3f col = colormap(h.colormap, 0.5f * (s.t_top + s.t_bottom));
      body_ += "<rect x=\"" + number(x0) + "\" y=\"" + number(s.y0) + "\" width=\"" + number(bar_w) + "\" height=\"" +
               number(s.y1 - s.y0) + "\" fill=\"" + colour(rgba(col.x(), col.y(), col.z())) + "\"/>\n";
    }
    body_ += "<rect x=\"" + number(x0) + "\" y=\"" + number(c->top) + "\" width=\"" + number(bar_w) + "\" height=\"" +
             number(c->bottom - c->top) + "\" fill=\"none\" stroke=\"" + colour(c->ink) + "\" stroke-width=\"1\"/>\n";
    for (const ColorbarTick& tick : c->ticks) {
      body_ += "<line x1=\"" + number(x1) + "\" y1=\"" + number(tick.y) + "\" x2=\"" + number(x_offset + c->tick_end) +
               "\" y2=\"" + number(tick.y) + "\" stroke=\"" + colour(c->ink) + "\" stroke-width=\"1\"/>\n";
      text(tick.text, x_offset + c->text_x, tick.y - 0.5f * fs, fs, c->ink);
    }
    if (!h.colorbar_label.empty()) text(h.colorbar_label, x_offset + c->title_x, c->title_bottom - fs, fs, c->ink, "middle");
  }
  const std::vector<PlacedLabel> placed = layout_labels(scene, camera, viewport, metrics);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const PlacedLabel& p = placed[i];
    if (!p.shown) continue;
    const Label& l = scene.labels[i];
    if (p.leader) {
      Color thin = l.color;
      thin.w() *= 0.7f;
      body_ += "<line x1=\"" + number(p.leader->first.x() + x_offset) + "\" y1=\"" + number(p.leader->first.y()) +
               "\" x2=\"" + number(p.leader->second.x() + x_offset) + "\" y2=\"" + number(p.leader->second.y()) +
               "\" stroke=\"" + colour(thin) + "\"" + opacity("stroke-opacity", thin) + " stroke-width=\"" +
               number(std::max(1.0f, 0.06f * l.size)) + "\"/>\n";
    }
    for (const PlacedRun& run : p.text.runs)
      text(run.text, p.origin.x() + run.x + x_offset, p.origin.y() + run.y, run.size, l.color, "start", l.halo);
  }
}

void SvgWriter::begin_group(int x, int y) {
  body_ += "<g transform=\"translate(" + std::to_string(x) + "," + std::to_string(y) + ")\">\n";
}

void SvgWriter::end_group() { body_ += "</g>\n"; }

std::string SvgWriter::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         std::to_string(width_) + "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " + std::to_string(width_) +
         " " + std::to_string(height_) + "\">\n" + body_ + "</svg>\n";
}

}  // namespace riemlab::render
