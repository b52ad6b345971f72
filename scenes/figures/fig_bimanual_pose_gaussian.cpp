// Fig. 8a, the bimanual pose Gaussian of Sec. IV in 3-D (metres, the robot's base frame: x
// forward, y to the robot's left, z up): the Gaussian on B = R^3 x S^3 x R^3 x S^3 projected on
// the two end-effectors: gray ellipsoids of one standard deviation of Sigma_xL, Sigma_xR centred
// at mu_xL, mu_xR; the mean orientations as frames (x1 red, x2 green, x3 blue), and at each axis
// tip the ellipse of that tip's covariance induced by the orientation's covariance
// (figure_data.hpp, axis_tip_covariance).
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "scenes/figures/bimanual_common.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using namespace riemlab::bimanual;
using detail::default_pose_camera;
using detail::frame_at;
using detail::number_or;

const render::Color kEllipsoidGray = render::rgba(0.55f, 0.55f, 0.58f, 0.32f);

// The smallest semi-axis a tip's ellipse is drawn with (metres, a few pixels at the design size):
// the left hand's x2 and x3 tips move along one line only (its rotations about x2 and x3 hardly
// vary, Sec. IV), and a line drawn across the axis's end would read as a "T", not as an ellipse.
constexpr double kMinDrawnSemiAxis = 0.004;

// The points tip + sqrt(l1) cos(a) v1 + sqrt(l2) sin(a) v2 of the two largest principal axes of
// a (rank-2) 3x3 covariance: its one-standard-deviation ellipse, each semi-axis at least
// kMinDrawnSemiAxis.
std::vector<Eigen::Vector3f> covariance_ellipse(const Vec3& centre, const Mat3& covariance) {
  const SymmetricEigen<3> eig = symmetric_eigen<3>(covariance);
  const Vec3 a = std::max(std::sqrt(std::max(eig.values[2], 0.0)), kMinDrawnSemiAxis) * eig.vectors.col(2);
  const Vec3 b = std::max(std::sqrt(std::max(eig.values[1], 0.0)), kMinDrawnSemiAxis) * eig.vectors.col(1);
  std::vector<Eigen::Vector3f> points;
  constexpr int kSegments = 48;
  for (int i = 0; i < kSegments; ++i) {
    const double t = 2.0 * std::numbers::pi * i / kSegments;
    points.push_back(to_float(centre + std::cos(t) * a + std::sin(t) * b));
  }
  return points;
}

// The symmetric square root V sqrt(D) V^T of a covariance (the ellipsoid's transform).
Mat3 covariance_root(const Mat3& covariance) {
  const SymmetricEigen<3> eig = symmetric_eigen<3>(covariance);
  return eig.vectors * eig.values.cwiseMax(0.0).cwiseSqrt().asDiagonal() * eig.vectors.transpose();
}

void draw_hand(render::Scene& scene, const HandSummary& h, double length, double sigma,
               const std::string& name) {
  render::Ellipsoid e;
  e.center = to_float(h.mean_position);
  e.transform = (sigma * covariance_root(h.position_covariance)).cast<float>();
  e.color = kEllipsoidGray;
  scene.ellipsoids.push_back(e);
  const render::Frame frame = frame_at(h.mean_position, h.axes, length, 5.0f);
  scene.frames.push_back(frame);
  for (int k = 0; k < 3; ++k) {
    const Vec3 tip = h.mean_position + length * h.axes.col(k);
    const Mat3 covariance = length * length * h.axis_tip_covariances[static_cast<std::size_t>(k)];
    scene.polylines.push_back(polyline(covariance_ellipse(tip, covariance), frame.colors[k], 3.0f, false, true));
  }
  scene.markers.push_back(marker(h.mean_position, palette::black, 9.0f));
  // The name at the mean position (the black disc), placed beside it by the label layout.
  scene.labels.push_back(label(name, h.mean_position, style::kLabelSize, palette::black));
}

json::Value hand_numbers(const HandSummary& h, double length, double sigma) {
  json::Value v;
  v.set("mean_position_m", to_json(h.mean_position));
  v.set("ellipsoid_transform", to_json(Mat3(sigma * covariance_root(h.position_covariance))));
  json::Value tips;
  for (int k = 0; k < 3; ++k) {
    json::Value t;
    t.set("axis", "x" + std::to_string(k + 1));
    t.set("tip_m", to_json(Vec3(h.mean_position + length * h.axes.col(k))));
    const Mat3 c = length * length * h.axis_tip_covariances[static_cast<std::size_t>(k)];
    t.set("tip_covariance_m2", to_json(c));
    t.set("tip_standard_deviations_m", to_json(Vec3(symmetric_eigen<3>(c).values.cwiseMax(0.0).cwiseSqrt())));
    tips.push_back(std::move(t));
  }
  v.set("axis_tips", std::move(tips));
  return v;
}

// Fig. 8a: {"data": CSV path, "axis_length": 0.005-1 (0.08), "ellipsoid_sigma": 0.1-5 (1),
// "show_demonstrations": bool (true)}. The Gaussian depends on the data alone: fitted when read.
struct BimanualPoseParameters final : FigureParametersOf<BimanualPoseParameters> {
  FigureHeader header;
  std::shared_ptr<const BimanualData> data;
  double length = 0.08;      // axis_length
  double sigma = 1.0;        // ellipsoid_sigma
  ConvergenceReport mle;     // the fit's report
  PoseModelSummary summary;  // of the Gaussian of every demonstration
  bool show_demonstrations = true;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.scalar(parameter_path("axis_length"), length);
    v.scalar(parameter_path("ellipsoid_sigma"), sigma);
    v.toggle(parameter_path("show_demonstrations"), show_demonstrations);
  }
};

}  // namespace

std::unique_ptr<FigureParameters> read_fig8a(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<BimanualPoseParameters>();
  out->header = read_header(config);
  out->data = read_bimanual_data(p);
  out->length = number_or(p, "axis_length", 0.08, 0.005, 1.0);
  out->sigma = number_or(p, "ellipsoid_sigma", 1.0, 0.1, 5.0);
  const Estimate<Bimanual> fit = fit_bimanual_model(out->data->demonstrations);
  out->mle = fit.report;
  out->summary = summarize_pose_model(fit.gaussian);
  if (p.contains("show_demonstrations")) out->show_demonstrations = p["show_demonstrations"].as_bool();
  return out;
}

Figure BimanualPoseParameters::build() const {
  const PoseModelSummary& s = summary;

  render::Scene scene = make_panel(header, figure_title(header, "the pose Gaussian on ℬ projected on the two hands"));
  scene.sphere.visible = false;
  if (!header.camera) scene.camera = default_pose_camera(0.5 * (s.left.mean_position + s.right.mean_position));
  if (show_demonstrations) {
    for (const Demonstration& d : data->demonstrations) {
      std::vector<Eigen::Vector3f> l, r;
      for (const Pose& pose : d.poses) {
        l.push_back(to_float(left_position(pose)));
        r.push_back(to_float(right_position(pose)));
      }
      scene.polylines.push_back(polyline(std::move(l), render::rgba(0.6f, 0.6f, 0.62f, 0.45f), 1.5f));
      scene.polylines.push_back(polyline(std::move(r), render::rgba(0.6f, 0.6f, 0.62f, 0.45f), 1.5f));
    }
  }
  draw_hand(scene, s.left, length, sigma, "left hand (L)");
  draw_hand(scene, s.right, length, sigma, "right hand (R)");
  style::add_notes(scene, {"thin gray: the hands' paths in the " + std::to_string(data->demonstrations.size()) +
                               " demonstrations; gray ellipsoids: 1 σ of the positions x_L, x_R about their means",
                           "frames: the mean orientations, x_1 red, x_2 green, x_3 blue; coloured ellipses: 1 σ of "
                           "the axis tips (the left hand's x_2, x_3 tips move along one line: their ellipses are flat)"},
                   2048.0);

  Figure fig = make_figure(header, std::move(scene),
                           "The pose Gaussian on R3 x S3 x R3 x S3 projected on the two "
                           "end-effectors (Fig. 8a): position ellipsoids, mean "
                           "orientations, covariance ellipses at the axis tips.");
  fig.numbers.set("data", data->path);
  fig.numbers.set("demonstrations", static_cast<int>(data->demonstrations.size()));
  fig.numbers.set("axis_length_m", length);
  fig.numbers.set("ellipsoid_sigma", sigma);
  fig.numbers.set("tip_ellipse_smallest_drawn_semi_axis_m", kMinDrawnSemiAxis);
  fig.numbers.set("axis_colours", "x1 red, x2 green, x3 blue (the paper's text names both this "
                                  "and x2 blue, x3 green)");
  fig.numbers.set("summary", bimanual::to_json(s));
  fig.numbers.set("left_drawn", hand_numbers(s.left, length, sigma));
  fig.numbers.set("right_drawn", hand_numbers(s.right, length, sigma));
  fig.aspect = 2.0;
  fig.framing = {{0}};
  record_convergence(fig, "MLE", fitted_poses(*data), {mle},
                     kBimanualMleNote);
  return fig;
}

}  // namespace riemlab::figures
