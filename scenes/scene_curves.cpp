// A scene file's curves (docs/scene-format.md): geodesics Exp_g(t Log_g(h)) between two points of
// S^2, and polylines through points of R^3, or of S^2 joined by geodesic arcs; solid or dashed,
// their widths in pixels or world units.
#include <utility>
#include <vector>

#include "scenes/scene_builder.hpp"
#include "scenes/scene_limits.hpp"
#include "scenes/sphere_curves.hpp"

namespace riemlab::scenes::detail {
namespace {

using render::rgba;

}  // namespace

void SceneBuilder::geodesic_arc(const json::Value& g) {
  check_members(g, {"from", "to", "color", "width", "dashed", "samples"});
  const Eigen::Vector3d a = sphere_point(g["from"]);
  const Eigen::Vector3d b = sphere_point(g["to"]);
  const int samples = g.contains("samples")
                          ? read_integer_in(g["samples"], kMinGeodesicSamples, kMaxGeodesicSamples)
                          : 64;
  count_line_points(g, samples);
  render::Polyline line;
  line.points = with_path(g, [&] { return geodesic(a, b, samples); });
  line.color = g.contains("color") ? read_color(g["color"]) : rgba(0.1f, 0.1f, 0.1f);
  line.width = static_cast<float>(
      g.contains("width") ? read_positive_at_most(g["width"], render::kMaxPixelSize) : 3.0);
  line.dashed = g.bool_or("dashed", false);
  scene().polylines.push_back(std::move(line));
}

void SceneBuilder::polyline(const json::Value& p) {
  check_members(p, {"points", "color", "width", "width_unit", "dashed", "dash", "closed",
                    "geodesic"});
  render::Polyline line;
  const json::Value& pts = p["points"];
  std::vector<Eigen::Vector3d> points;
  const bool on_sphere = p.bool_or("geodesic", false);
  line.closed = p.bool_or("closed", false);
  // Each arc between geodesic points is drawn with kArcSamples points.
  const long long per_point = on_sphere ? kArcSamples - 1 : 1;
  count_line_points(pts, static_cast<long long>(pts.as_array().size()) * per_point);
  for (const json::Value& x : pts.as_array()) {
    points.push_back(on_sphere ? read_unit_vector(x) : read_position(x));
  }
  if (points.size() < 2) fail(pts, "expected at least two points");
  if (on_sphere) {
    // Consecutive points joined by geodesic arcs.
    const std::size_t n = points.size();
    const std::size_t arcs = line.closed ? n : n - 1;
    for (std::size_t i = 0; i < arcs; ++i) {
      auto arc = with_path(pts, [&] { return geodesic(points[i], points[(i + 1) % n], kArcSamples); });
      if (!line.points.empty()) arc.erase(arc.begin());
      line.points.insert(line.points.end(), arc.begin(), arc.end());
    }
    if (line.closed) line.points.pop_back();
  } else {
    for (const auto& x : points) line.points.push_back(x.cast<float>());
  }
  if (const auto* c = p.find("color")) line.color = read_color(*c);
  if (const auto* u = p.find("width_unit")) {
    line.width_unit = read_choice(*u, {"pixels", "world"}) == 1 ? render::WidthUnit::world
                                                                : render::WidthUnit::pixels;
  }
  if (const auto* w = p.find("width")) {
    line.width = static_cast<float>(read_positive_at_most(
        *w, line.width_unit == render::WidthUnit::pixels ? render::kMaxPixelSize
                                                         : render::kMaxWorldCoordinate));
  }
  line.dashed = p.bool_or("dashed", false);
  if (const auto* d = p.find("dash")) {
    const Eigen::Vector2d dg = read_vec2(*d);
    const auto ok = [](double x) { return x >= kMinDashLength && x <= render::kMaxWorldCoordinate; };
    if (!ok(dg[0]) || !ok(dg[1])) {
      fail(*d, "expected [dash, gap], both in [" + format(kMinDashLength) + ", " +
                   format(render::kMaxWorldCoordinate) + "] (world arc length), got [" +
                   format(dg[0]) + ", " + format(dg[1]) + "]");
    }
    line.dash_length = static_cast<float>(dg[0]);
    line.gap_length = static_cast<float>(dg[1]);
  }
  scene().polylines.push_back(std::move(line));
}

}  // namespace riemlab::scenes::detail
