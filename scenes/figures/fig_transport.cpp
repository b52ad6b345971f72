// Fig. 2: tangent bases and parallel transport on S^2 (eqs. 3-5). (a) The basis of T_g is
// R_e^g B2, the basis at e carried along the geodesic from e: the bases are aligned with respect to
// e (transport from e to g is the identity in these coordinates). (b) When g and h are not on one
// geodesic through e, the bases of T_g and T_h are misaligned: the same coordinates p name
// different directions (gray), and parallel transport A||_g^h(p) = R p (eq. 4) compensates the
// misalignment, keeping the vector's angle to the geodesic g -> h.
#include <cmath>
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

// The tangent plane at g with its basis: first vector red, second green.
void draw_basis(render::Scene& scene, const Vec3& g, double length, double plane_half_size) {
  scene.tangent_planes.push_back(tangent_plane(g, plane_half_size));
  const Eigen::Matrix<double, 3, 2> b = S2::tangent_basis(g);
  add_arrow(scene, g, length * b.col(0), palette::red, 5.0f);
  add_arrow(scene, g, length * b.col(1), palette::green, 5.0f);
  scene.markers.push_back(marker(g, palette::black, 12.0f));
}

double angle_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

// Fig. 2a: {"points": [point, ...], "basis_length": 0.05-1 (0.3)}.
struct TransportBasesParameters final : FigureParametersOf<TransportBasesParameters> {
  FigureHeader header;
  double length = 0.3;  // of the drawn basis vectors
  std::vector<Vec3> points;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    for (std::size_t i = 0; i < points.size(); ++i) v.point(parameter_path("points", i), points[i]);
    v.scalar(parameter_path("basis_length"), length);
  }
};

// Fig. 2b: {"g", "h": points, "vector": [2] (p in T_g's basis), "basis_length": 0.05-1 (0.3)}.
struct TransportMisalignmentParameters final : FigureParametersOf<TransportMisalignmentParameters> {
  FigureHeader header;
  Vec3 g, h;
  Eigen::Vector2d v;  // p, in the coordinates of T_g
  double length = 0.3;

  Figure build() const override;
  void visit(ParameterVisitor& visitor) override {
    visitor.point(parameter_path("g"), g);
    visitor.point(parameter_path("h"), h);
    visitor.scalar(parameter_path("basis_length"), length);
  }
};

}  // namespace

std::unique_ptr<FigureParameters> read_fig2a(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<TransportBasesParameters>();
  out->header = read_header(config);
  if (p.contains("basis_length")) out->length = read_number_in(p["basis_length"], 0.05, 1.0);
  for (const json::Value& item : p["points"].as_array()) out->points.push_back(read_sphere_point(item));
  return out;
}

std::unique_ptr<FigureParameters> read_fig2b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<TransportMisalignmentParameters>();
  out->header = read_header(config);
  out->g = read_sphere_point(p["g"]);
  out->h = read_sphere_point(p["h"]);
  out->v = read_vector(p["vector"], 2);
  if (p.contains("basis_length")) out->length = read_number_in(p["basis_length"], 0.05, 1.0);
  return out;
}

Figure TransportBasesParameters::build() const {
  const double half = 0.75 * length;
  const Vec3 e = S2::origin();
  std::vector<Vec3> focus{e};
  focus.insert(focus.end(), points.begin(), points.end());

  render::Scene scene = make_panel(header, figure_title(header, "tangent bases R_e^gB_2 aligned with respect to e"), focus);
  draw_basis(scene, e, length, half);
  scene.labels.push_back(label("e", e, 28.0f));
  json::Value shown;
  int index = 0;
  for (const Vec3& g : points) {
    scene.polylines.push_back(polyline(geodesic_arc(e, g), palette::gray, 3.0f, true));
    draw_basis(scene, g, length, half);
    scene.labels.push_back(label("g_" + std::to_string(++index), g, 26.0f));
    json::Value entry;
    entry.set("g", to_json(g));
    entry.set("basis", to_json(S2::tangent_basis(g)));
    entry.set("transport_from_e", to_json(S2::transport(e, g)));
    shown.push_back(std::move(entry));
  }
  style::add_notes(scene, {"red, green: the first and second vectors of each tangent basis R_e^gB_2, carried from e "
                           "along the dashed geodesics: transport from e to g is the identity in them (" +
                           style::eq(4) + ")"});
  Figure fig = make_figure(header, std::move(scene),
                           "Tangent bases R_e^g B2 (red: first, green: second basis "
                           "vector) aligned with respect to e along geodesics from e.");
  fig.framing = {{0}};
  fig.numbers.set("basis_at_e", to_json(S2::tangent_basis(e)));
  fig.numbers.set("points", std::move(shown));
  return fig;
}

Figure TransportMisalignmentParameters::build() const {
  const Vec3 e = S2::origin();

  const Eigen::Matrix2d r = S2::transport(g, h);
  const Eigen::Vector2d moved = r * v;
  const Eigen::Vector2d g_to_h = S2::log(g, h), h_from_g = -S2::log(h, g);

  render::Scene scene =
      make_panel(header, figure_title(header, "misalignment of T_gℳ and T_hℳ, and parallel transport"), {e, g, h, g, h});
  scene.polylines.push_back(polyline(geodesic_arc(e, g), palette::gray, 3.0f, true));
  scene.polylines.push_back(polyline(geodesic_arc(e, h), palette::gray, 3.0f, true));
  scene.polylines.push_back(polyline(geodesic_arc(g, h), palette::black, 4.0f));
  scene.markers.push_back(marker(e, palette::black, 12.0f));
  scene.labels.push_back(label("e", e, 28.0f));
  draw_basis(scene, g, length, 0.75 * length);
  draw_basis(scene, h, length, 0.75 * length);
  scene.labels.push_back(label("g", g, 28.0f));
  scene.labels.push_back(label("h", h, 28.0f));
  const Eigen::Matrix<double, 3, 2> bg = S2::tangent_basis(g), bh = S2::tangent_basis(h);
  add_arrow(scene, g, bg * v, palette::orange, 6.0f);
  add_arrow(scene, h, bh * v, palette::dark_gray, 5.0f, true);  // same coordinates: misaligned
  add_arrow(scene, h, bh * moved, palette::orange, 6.0f);       // transported
  scene.labels.push_back(label("p", g + bg * v, 26.0f, palette::orange));
  scene.labels.push_back(label("A∥_g^h(p)", h + bh * moved, 26.0f, palette::orange));
  scene.labels.push_back(label("p, same coordinates", h + bh * v, 22.0f, palette::dark_gray));
  style::add_notes(scene, {"red, green: the tangent bases R_e^gB_2; orange: p at g and its transport A∥_g^h(p) to h (" +
                           style::eq(4) + "); dashed gray: p's coordinates used in T_hℳ unchanged"});

  Figure fig = make_figure(header, std::move(scene),
                           "Misalignment of the bases of T_g and T_h (same coordinates "
                           "p in gray) and the parallel transport compensating it "
                           "(orange).");
  fig.framing = {{0}};
  fig.numbers.set("g", to_json(g));
  fig.numbers.set("h", to_json(h));
  fig.numbers.set("basis_at_g", to_json(bg));
  fig.numbers.set("basis_at_h", to_json(bh));
  fig.numbers.set("p", to_json(v));
  fig.numbers.set("transport_g_to_h", to_json(r));
  fig.numbers.set("transported_p", to_json(moved));
  fig.numbers.set("misalignment_angle", std::atan2(r(1, 0), r(0, 0)));
  fig.numbers.set("angle_p_to_geodesic_at_g", angle_between(g_to_h, v));
  fig.numbers.set("angle_transported_p_to_geodesic_at_h", angle_between(h_from_g, moved));
  return fig;
}

}  // namespace riemlab::figures
