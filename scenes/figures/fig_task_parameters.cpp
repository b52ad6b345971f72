// Fig. 4: task parameters A (a linear map of T_e, here a rotation) and b (a point of S^2) applied
// to a Gaussian on S^2 (Sec. III-D, eqs. 26-27; engine/mixture/task_parameters.hpp).
// (a) The rotation A in the tangent space of e: mu_A = Exp_e(A Log_e(mu)), Sigma_A = A Sigma A^T.
// (b) Then the translation to b: mu_A,b = Exp_b(A Log_e(mu)) = A_e^b(Exp_e(A Log_e(mu))), and the
// covariance transported from b to mu_A,b, which keeps its orientation relative to the frame. The
// transport turns the covariance's coordinates by the misalignment of T_b and T_mu_A,b (the area
// of the triangle e, b, mu_A,b: tens of degrees when b is far from e and A Log_e(mu) points across
// the geodesic from e to b); without it (dark gray, dashed) the covariance would be turned by that
// much. The rotated Gaussian of (a) is drawn in (b) as in (a), blue.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "scenes/figures/config_reader.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/typed/task_parameters.hpp"

namespace riemlab::figures {
namespace {
using Vec3 = Eigen::Vector3d;

// What both panels start from: N(mu, Sigma), A and b.
struct TaskParameterFigure {
  Gaussian<S2> local;
  Eigen::Matrix2d a;
  Vec3 b;
};

// Fig. 4a and 4b: {"gaussian": {"mean": point, "covariance": 2 x 2}, "rotation_deg": A's angle,
// "b": point}.
struct TaskFrameParameters final : FigureParametersOf<TaskFrameParameters> {
  FigureHeader header;
  bool translate = false;  // Fig. 4b (then the translation b), not 4a
  Vec3 mean;
  Eigen::Matrix2d covariance;
  double rotation_deg = 0.0;
  Vec3 b;

  Figure build() const override { return translate ? build_translation() : build_rotation(); }
  void visit(ParameterVisitor& v) override {
    v.gaussian(parameter_path("gaussian"), mean, covariance);
    v.point(parameter_path("b"), b);
    v.scalar(parameter_path("rotation_deg"), rotation_deg);
  }

  Figure build_rotation() const;     // Fig. 4a
  Figure build_translation() const;  // Fig. 4b
  // A = the rotation by rotation_deg.
  TaskParameterFigure resolved() const {
    const double angle = rotation_deg * std::numbers::pi / 180.0;
    Eigen::Matrix2d a;
    a << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    return {Gaussian<S2>(mean, covariance), a, b};
  }
};

std::unique_ptr<FigureParameters> read_task_frame(const json::Value& config, bool translate) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<TaskFrameParameters>();
  out->header = read_header(config);
  out->translate = translate;
  out->mean = read_sphere_point(p["gaussian"]["mean"]);
  out->covariance = scenes::read_covariance(p["gaussian"]["covariance"], 2);
  static_cast<void>(Gaussian<S2>(out->mean, out->covariance));  // its errors, before rotation_deg's
  out->rotation_deg = p["rotation_deg"].number();
  out->b = read_sphere_point(p["b"]);
  return out;
}

// A frame at b: its tangent plane, the basis at b (gray) and the basis turned by A (red, green).
void draw_frame(render::Scene& scene, const Vec3& b, const Eigen::Matrix2d& a, double length) {
  scene.tangent_planes.push_back(tangent_plane(b, 0.8 * length));
  const Eigen::Matrix<double, 3, 2> basis = S2::tangent_basis(b);
  add_arrow(scene, b, length * basis.col(0), palette::gray, 3.0f, true);
  add_arrow(scene, b, length * basis.col(1), palette::gray, 3.0f, true);
  add_arrow(scene, b, length * basis * a.col(0), palette::red, 5.0f);
  add_arrow(scene, b, length * basis * a.col(1), palette::green, 5.0f);
  scene.markers.push_back(marker(b, palette::black, 12.0f));
}

void draw_gaussian(render::Scene& scene, const Gaussian<S2>& g, const render::Color& color,
                   float width, bool dashed = false) {
  scene.polylines.push_back(polyline(sphere_ellipse(g, 1.0), color, width, dashed, true));
  scene.polylines.push_back(polyline(sphere_ellipse(g, 2.0), color, 0.6f * width, dashed, true));
  scene.markers.push_back(marker(g.mean(), color, 12.0f));
}

json::Value common_numbers(const TaskParameterFigure& f) {
  json::Value n;
  n.set("local_gaussian", to_json(f.local));
  n.set("A", to_json(f.a));
  n.set("b", to_json(f.b));
  return n;
}

}  // namespace

std::unique_ptr<FigureParameters> read_fig4a(const json::Value& config) { return read_task_frame(config, false); }
std::unique_ptr<FigureParameters> read_fig4b(const json::Value& config) { return read_task_frame(config, true); }

Figure TaskFrameParameters::build_rotation() const {
  const TaskParameterFigure f = resolved();
  const Gaussian<S2> rotated = TaskParameters<S2>(f.a, S2::origin()).to_global(f.local);

  render::Scene scene = make_panel(header, figure_title(header, "task parameters, the rotation A in T_eℳ"),
                                   {S2::origin(), f.local.mean(), rotated.mean()});
  draw_frame(scene, S2::origin(), f.a, 0.35);
  draw_gaussian(scene, f.local, palette::gray, 4.0f, true);
  draw_gaussian(scene, rotated, palette::blue, 5.0f);
  scene.labels.push_back(label("e", S2::origin(), 28.0f));
  scene.labels.push_back(label("N(μ, Σ)", f.local.mean(), style::kLabelSize, palette::dark_gray));
  scene.labels.push_back(label("N(μ_A, AΣAᵀ)", rotated.mean(), style::kLabelSize, palette::blue));
  style::add_notes(scene, {"gray: the frame at e and N(μ, Σ); red, green: the frame turned by A; blue: "
                           "μ_A = Exp_e(A Log_e(μ)) and AΣAᵀ (" + style::eqs(26, 27) + " with b = e)"});

  Figure fig = make_figure(header, std::move(scene),
                           "Task parameters on S^2: the rotation A in T_e (gray: the "
                           "Gaussian, blue: rotated by A).");
  fig.framing = {{0}};
  json::Value n = common_numbers(f);
  n.set("rotated_gaussian", to_json(rotated));
  for (auto& [k, v] : n.as_object()) fig.numbers.set(k, v);
  return fig;
}

Figure TaskFrameParameters::build_translation() const {
  const TaskParameterFigure f = resolved();
  const Gaussian<S2> rotated = TaskParameters<S2>(f.a, S2::origin()).to_global(f.local);
  const Gaussian<S2> moved = TaskParameters<S2>(f.a, f.b).to_global(f.local);
  // Without transport the covariance would keep its coordinates at mu_A,b (misaligned).
  const Eigen::Matrix2d r = S2::transport(f.b, moved.mean());

  render::Scene scene = make_panel(header, figure_title(header, "task parameters, then the translation b"),
                                   {S2::origin(), f.b, moved.mean()});
  draw_frame(scene, S2::origin(), f.a, 0.3);
  draw_frame(scene, f.b, f.a, 0.3);
  scene.polylines.push_back(polyline(geodesic_arc(S2::origin(), f.b), palette::gray, 3.0f, true));
  scene.polylines.push_back(polyline(geodesic_arc(rotated.mean(), moved.mean()), palette::gray, 3.0f, true));
  draw_gaussian(scene, rotated, palette::blue, 4.0f);
  // The ghost: A Sigma A^T used at mu_A,b without transport (its coordinates kept, misaligned).
  const Gaussian<S2> untransported(moved.mean(), rotated.covariance());
  scene.polylines.push_back(polyline(sphere_ellipse(untransported, 1.0), palette::dark_gray, 3.0f, true, true));
  scene.polylines.push_back(polyline(sphere_ellipse(untransported, 2.0), palette::dark_gray, 2.0f, true, true));
  draw_gaussian(scene, moved, palette::red, 5.0f);
  scene.labels.push_back(label("e", S2::origin(), 28.0f));
  scene.labels.push_back(label("b", f.b, 28.0f));
  scene.labels.push_back(label("N(μ_A, AΣAᵀ)", rotated.mean(), style::kLabelSize, palette::blue));
  scene.labels.push_back(label("N(μ_{A,b}, Σ_{A,b})", moved.mean(), style::kLabelSize, palette::red));
  const double turn = std::atan2(r(1, 0), r(0, 0)) * 180.0 / std::numbers::pi;
  char turned[32];
  std::snprintf(turned, sizeof turned, "%.0f°", std::abs(turn));
  style::add_notes(scene, {"blue: the rotated Gaussian of (a); red: moved to b, Σ_{A,b} transported from b to μ_{A,b} (" +
                           style::eqs(26, 27) + "); dashed: without transport, turned by " + turned});

  Figure fig = make_figure(header, std::move(scene),
                           "Task parameters on S^2: the result of (a) moved to b, "
                           "the covariance transported from b to mu_A,b (eqs. 26-27).");
  fig.framing = {{0}};
  json::Value n = common_numbers(f);
  n.set("rotated_gaussian", to_json(rotated));
  n.set("moved_gaussian", to_json(moved));
  n.set("transport_b_to_mean", to_json(r));
  n.set("transport_angle_deg", turn);
  n.set("untransported_covariance_at_moved_mean", to_json(untransported.covariance()));
  n.set("distance_e_to_rotated_mean", S2::distance(S2::origin(), rotated.mean()));
  n.set("distance_b_to_moved_mean", S2::distance(f.b, moved.mean()));
  for (auto& [k, v] : n.as_object()) fig.numbers.set(k, v);
  return fig;
}

}  // namespace riemlab::figures
