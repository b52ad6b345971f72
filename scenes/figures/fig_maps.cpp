// Fig. 1: the manifold maps of S^2 (Table I, eqs. 1-2). (a) Exp_g and Log_g between the sphere
// and its tangent space at g: each point p on the sphere and its image Log_g(p) in T_g, at the
// same distance from g (the maps preserve distance). (b) The action A_g^h(p_g) = R_e^h R_e^g^T p_g
// moves p_g, a point given relative to g, to p_h with d(p_h, h) = d(p_g, g) (black lines); the
// dashed lines are the geodesics along which g and p_g are moved.
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;

// Fig. 1a: {"g": point, "points": [point, ...], "plane_half_size": 0.1-3 (1)}.
struct ExpLogParameters final : FigureParametersOf<ExpLogParameters> {
  FigureHeader header;
  Vec3 g;
  std::vector<Vec3> points;
  double half = 1.0;  // half the side of the drawn tangent plane

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.point(parameter_path("g"), g);
    for (std::size_t i = 0; i < points.size(); ++i) v.point(parameter_path("points", i), points[i]);
    v.scalar(parameter_path("plane_half_size"), half);
  }
};

// Fig. 1b: {"g", "h", "p_g": points}.
struct ActionParameters final : FigureParametersOf<ActionParameters> {
  FigureHeader header;
  Vec3 g, h, pg;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.point(parameter_path("g"), g);
    v.point(parameter_path("h"), h);
    v.point(parameter_path("p_g"), pg);
  }
};

}  // namespace

std::unique_ptr<FigureParameters> read_fig1a(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<ExpLogParameters>();
  out->header = read_header(config);
  out->g = read_sphere_point(p["g"]);
  if (p.contains("plane_half_size")) out->half = read_number_in(p["plane_half_size"], 0.1, 3.0);
  for (const json::Value& item : p["points"].as_array()) out->points.push_back(read_sphere_point(item));
  return out;
}

std::unique_ptr<FigureParameters> read_fig1b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<ActionParameters>();
  out->header = read_header(config);
  out->g = read_sphere_point(p["g"]);
  out->h = read_sphere_point(p["h"]);
  out->pg = read_sphere_point(p["p_g"]);
  return out;
}

Figure ExpLogParameters::build() const {
  render::Scene scene =
      make_panel(header, figure_title(header, "Exp and Log between S² and its tangent space at g"), {g});
  scene.tangent_planes.push_back(tangent_plane(g, half));
  scene.labels.push_back(label("T_gℳ", tangent_point(g, Eigen::Vector2d(0.75 * half, 0.8 * half)), 26.0f));
  scene.markers.push_back(marker(g, palette::black, 16.0f));
  scene.labels.push_back(label("g", g, 28.0f));

  json::Value shown;
  int index = 0;
  for (const Vec3& x : points) {
    const Eigen::Vector2d v = S2::log(g, x);
    const Vec3 in_plane = tangent_point(g, v);
    const Vec3 back = S2::exp(g, v);
    const std::string n = std::to_string(++index);
    scene.polylines.push_back(polyline(geodesic_arc(g, x), palette::red, 5.0f));
    scene.polylines.push_back(polyline({to_float(g), to_float(in_plane)}, palette::blue, 5.0f));
    // Exp / Log correspondence: a dashed line from the sphere point to its image in the plane.
    scene.polylines.push_back(polyline({to_float(x), to_float(in_plane)}, palette::gray, 3.0f, true));
    scene.markers.push_back(marker(x, palette::red, 16.0f));
    scene.markers.push_back(marker(in_plane, palette::blue, 16.0f));
    const std::string p_name = "p_" + n, log_name = "Log_g(p_" + n + ")";
    scene.labels.push_back(label(p_name, x, 26.0f, palette::red));
    scene.labels.push_back(label(log_name, in_plane, 26.0f, palette::blue));

    json::Value e;
    e.set("p", to_json(x));
    e.set("log_g_p", to_json(v));
    e.set("log_g_p_world", to_json(in_plane));
    e.set("norm_log_g_p", v.norm());
    e.set("geodesic_distance", S2::distance(g, x));
    e.set("exp_g_log_g_p", to_json(back));
    e.set("round_trip_error", (back - x).norm());
    shown.push_back(std::move(e));
  }

  style::add_notes(scene, {"red: the geodesics from g to p_1, p_2 on S²; blue: their images Log_g(p_1), Log_g(p_2) "
                           "in T_gℳ, of the same lengths; dashed: each point to its image (Exp_g and Log_g, " +
                           style::eqs(1, 2) + ")"});
  Figure fig = make_figure(header, std::move(scene),
                           "Exp and Log between S^2 and its tangent space at g "
                           "(red: geodesics on the sphere, blue: their images in T_g).");
  fig.framing = {{0}};
  fig.numbers.set("g", to_json(g));
  fig.numbers.set("tangent_basis_at_g", to_json(S2::tangent_basis(g)));
  fig.numbers.set("points", std::move(shown));
  return fig;
}

Figure ActionParameters::build() const {
  const Vec3 ph = S2::action(g, h, pg);

  render::Scene scene = make_panel(header, figure_title(header, "the action A_g^h(p_g)"), {g, h, pg, ph});
  scene.polylines.push_back(polyline(geodesic_arc(g, h), palette::gray, 3.5f, true));
  scene.polylines.push_back(polyline(geodesic_arc(pg, ph), palette::gray, 3.5f, true));
  scene.polylines.push_back(polyline(geodesic_arc(g, pg), palette::black, 5.0f));
  scene.polylines.push_back(polyline(geodesic_arc(h, ph), palette::black, 5.0f));
  scene.markers.push_back(marker(g, palette::black, 16.0f));
  scene.markers.push_back(marker(h, palette::black, 16.0f));
  scene.markers.push_back(marker(pg, palette::red, 16.0f));
  scene.markers.push_back(marker(ph, palette::blue, 16.0f));
  scene.labels.push_back(label("g", g, 28.0f));
  scene.labels.push_back(label("h", h, 28.0f));
  scene.labels.push_back(label("p_g", pg, 28.0f, palette::red));
  scene.labels.push_back(label("p_h = A_g^h(p_g)", ph, 28.0f, palette::blue));
  style::add_notes(scene, {"dashed: the geodesics along which g and p_g move; black: d(g, p_g) = d(h, p_h)"});

  Figure fig = make_figure(header, std::move(scene),
                           "The action A_g^h(p_g) moves p_g to p_h along a geodesic "
                           "(dashed) so that d(p_h, h) = d(p_g, g) (black lines).");
  fig.framing = {{0}};
  fig.numbers.set("g", to_json(g));
  fig.numbers.set("h", to_json(h));
  fig.numbers.set("p_g", to_json(pg));
  fig.numbers.set("p_h", to_json(ph));
  fig.numbers.set("distance_g_p_g", S2::distance(g, pg));
  fig.numbers.set("distance_h_p_h", S2::distance(h, ph));
  fig.numbers.set("log_g_p_g", to_json(S2::log(g, pg)));
  fig.numbers.set("log_h_p_h", to_json(S2::log(h, ph)));
  return fig;
}

}  // namespace riemlab::figures
