#include "app/figures/fig_bimanual.hpp"

#include <filesystem>
#include <span>

#include "app/figures/figure_config.hpp"
#include "app/figures/sphere_drawing.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/errors.hpp"

namespace riemlab::figures {

BimanualData read_bimanual_data(const json::Value& parameters) {
  BimanualData data;
  const json::Value* v = parameters.find("data");
  if (v == nullptr) {
    data.path = bimanual::bundled_pouring_csv_path();
  } else {
    const std::filesystem::path given = v->string();
    if (given.empty()) throw json::TypeError(v->path() + ": expected a CSV path, got an empty string");
    // The source root is two levels above assets/figures.
    data.path = given.is_absolute() ? given.string()
                                    : (default_figure_dir().parent_path().parent_path() / given).string();
  }
  const std::string where = (v ? v->path() : std::string("parameters.data (default)")) + ": '" +
                            data.path + "'";
  if (!std::filesystem::is_regular_file(data.path))
    throw json::TypeError(where + ": no such file (a CSV of demonstrations, docs/bimanual.md)");
  try {
    data.demonstrations = bimanual::read_pouring_csv(data.path);
  } catch (const std::exception& e) {
    throw json::TypeError(where + ": " + e.what());
  }
  return data;
}

Gaussian<bimanual::Bimanual> fit_bimanual_model(const std::vector<bimanual::Demonstration>& demos,
                                                int excluded) {
  std::vector<const bimanual::Demonstration*> used;
  for (const bimanual::Demonstration& d : demos)
    if (d.id != excluded) used.push_back(&d);
  if (used.empty()) throw DataError("no demonstration left to fit the pose model to");
  return bimanual::fit_pose_model(std::span<const bimanual::Demonstration* const>(used)).gaussian;
}

// ---- the flat canvas ----

Canvas::Canvas() {
  scene_.background = palette::white;
  scene_.sphere.visible = false;
  render::Camera& c = scene_.camera;
  c.orthographic = true;
  c.azimuth_deg = -90.0;  // looking along +y: right is +x, up is +z
  c.elevation_deg = 0.0;
  c.distance = 4.0;
  c.target = Eigen::Vector3d(0.5, 0.0, 0.5);
  c.ortho_height = 1.0;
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
  // The overlay puts the text's bottom-left corner at anchor + offset (and a line is `size` high).
  l.offset = Eigen::Vector2f(static_cast<float>(-align_x * text_width(s, size)),
                             static_cast<float>((1.0 - align_y) * size));
  scene_.labels.push_back(std::move(l));
}

double text_width(const std::string& s, double size) {
  // DejaVu Sans advances in em (from its hmtx table, rounded), by character class.
  double em = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {  // a UTF-8 sequence (Greek, operators): one glyph of about 0.65 em
      if ((c & 0xC0) == 0xC0) em += 0.65;
      continue;
    }
    if (c >= '0' && c <= '9') em += 0.636;
    else if (c == ' ' || c == '.' || c == ',' || c == ':' || c == ';' || c == '|' || c == '/') em += 0.33;
    else if (c == 'i' || c == 'l' || c == 'j' || c == '\'') em += 0.28;
    else if (c == 'f' || c == 't' || c == 'r' || c == '(' || c == ')' || c == '-') em += 0.39;
    else if (c == 'm') em += 0.97;
    else if (c == 'w') em += 0.82;
    else if (c == '=' || c == '+' || c == '<' || c == '>') em += 0.84;
    else if (c >= 'A' && c <= 'Z') em += 0.72;
    else em += 0.6;
  }
  return em * size;
}

}  // namespace riemlab::figures
