// The bimanual poses of Sec. IV in 3-D (metres, the robot's base frame: x forward, y to the
// robot's left, z up):
//   Fig. 8a  the pose Gaussian on B = R^3 x S^3 x R^3 x S^3 projected on the two end-effectors:
//            gray ellipsoids of one standard deviation of Sigma_xL, Sigma_xR centred at mu_xL,
//            mu_xR; the mean orientations as frames (x1 red, x2 green, x3 blue), and at each axis
//            tip the ellipse of that tip's covariance induced by the orientation's covariance
//            (figure_data.hpp, axis_tip_covariance).
//   Fig. 6   snapshots of a demonstration (left column) beside its reproduction (middle column):
//            the same left pose and right position, the right orientation replaced by the mean of
//            P(q_R | x_R, q_L, x_L) (eqs. 16-18). The reproduction's inputs can be moved (offsets
//            of x_L and x_R, a turn of q_L about the vertical) to see q_R adapt (Sec. IV: "the
//            orientation of the right hand correctly adapts to the position of the right hand and
//            the pose of the left hand"). Right column: a reproduction at a location outside the
//            demonstrated area ("This behavior generalizes outside the demonstration area"), the
//            inputs and the reference q_R drawn by the data's generator there, with its error.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/framing.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_generator.hpp"
#include "engine/errors.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using namespace riemlab::bimanual;

const render::Color kEllipsoidGray = render::rgba(0.55f, 0.55f, 0.58f, 0.32f);

double number_or(const json::Value& p, const char* key, double fallback, double low, double high) {
  const json::Value* v = p.find(key);
  return v ? read_number_in(*v, low, high) : fallback;
}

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

render::Frame frame_at(const Vec3& origin, const Mat3& axes, double length, float width) {
  render::Frame f;
  f.origin = to_float(origin);
  f.axes = (axes * length).cast<float>();
  f.width = width;
  return f;
}

// The default view: from behind the robot, above its right shoulder, so that the left hand is on
// the left (Sec. IV: "left and right seen from the robot's perspective").
render::Camera default_pose_camera(const Vec3& target) {
  render::Camera c;
  c.azimuth_deg = 200.0;
  c.elevation_deg = 28.0;
  c.distance = 1.6;
  c.fov_deg = 38.0;
  c.target = target;
  return c;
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

// ---- Fig. 6 ----

struct Offsets {
  Vec3 left = Vec3::Zero(), right = Vec3::Zero();
  double left_yaw_deg = 0.0;
  bool any() const { return left.norm() > 0 || right.norm() > 0 || left_yaw_deg != 0.0; }
};

Offsets read_offsets(const json::Value& p) {
  Offsets o;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    o.left[i] = number_or(p, ("left_offset_" + std::string(axes[i])).c_str(), 0.0, -1.0, 1.0);
    o.right[i] = number_or(p, ("right_offset_" + std::string(axes[i])).c_str(), 0.0, -1.0, 1.0);
  }
  o.left_yaw_deg = number_or(p, "left_yaw_deg", 0.0, -180.0, 180.0);
  return o;
}

// The demonstration with the reproduction's inputs moved: x_L + dL, Rz(yaw) q_L, x_R + dR.
Demonstration moved(const Demonstration& d, const Offsets& o) {
  Demonstration out = d;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(o.left_yaw_deg * std::numbers::pi / 180.0, Vec3::UnitZ()));
  for (Pose& pose : out.poses) {
    Bimanual::point<kLeftPosition>(pose) += o.left;
    Bimanual::point<kRightPosition>(pose) += o.right;
    const S3::Point q = left_orientation(pose);
    const Eigen::Quaterniond turned = turn * Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    Bimanual::point<kLeftOrientation>(pose) << turned.w(), turned.x(), turned.y(), turned.z();
  }
  return out;
}

const Demonstration& find_demonstration(const std::vector<Demonstration>& demos, const json::Value& v) {
  const int id = v.integer();
  for (const Demonstration& d : demos)
    if (d.id == id) return d;
  throw json::TypeError(v.path() + ": no demonstration with id " + std::to_string(id) + " (the data hold " +
                        std::to_string(demos.size()) + ")");
}

std::vector<std::size_t> snapshot_indices(const json::Value* v, const Demonstration& d) {
  std::vector<double> times = {0.5, 3.0, 4.0, 5.0, 6.0, 7.0, 9.5};
  if (v) times = v->numbers();
  if (times.empty() || times.size() > 12)
    throw json::TypeError((v ? v->path() : std::string("snapshot_times")) + ": expected 1 to 12 snapshot times (s)");
  std::vector<std::size_t> out;
  for (double t : times) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < d.time.size(); ++i)
      if (std::abs(d.time[i] - t) < std::abs(d.time[best] - t)) best = i;
    out.push_back(best);
  }
  return out;
}

std::string seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "t = %.1f s", t);
  return b;
}

// A snapshot: one pose drawn as the two hands' frames, with a gray line between the hands.
struct Snapshot {
  Pose pose;            // what is drawn
  S3::Point ghost;      // a second right orientation drawn thin and gray (the demonstrated one)
  bool has_ghost = false;
  std::string note;     // written at the left of the snapshot
  float note_size = 20.0f;
  bool name_hands = false;  // label the hands L and R
};

// One snapshot drawn at `shift`: the hands' frames, a dashed line between them, the ghost right
// frame behind, the hand names; its note right-aligned at note_at(row), row the hands' mean height
// on the screen. Returns where the hands were drawn.
std::pair<Vec3, Vec3> draw_snapshot(render::Scene& scene, const Snapshot& shot, const Vec3& shift, double length,
                                    const std::function<Vec3(double)>& note_at, bool first_column) {
  const render::Camera& cam = scene.camera;
  const Vec3 up = cam.up(), forward = cam.forward();
  const Vec3 xl = left_position(shot.pose) + shift, xr = right_position(shot.pose) + shift;
  scene.polylines.push_back(polyline({to_float(xl), to_float(xr)}, palette::light_gray, 2.0f, true));
  if (shot.has_ghost) {
    // Behind the drawn frame (pushed away from the eye), so that the coloured one is on top.
    render::Frame g = frame_at(xr + 2.0 * length * forward, rotation_matrix(shot.ghost), length, 2.5f);
    g.colors = {palette::light_gray, palette::light_gray, palette::light_gray};
    scene.frames.push_back(g);
  }
  scene.frames.push_back(frame_at(xl, rotation_matrix(left_orientation(shot.pose)), length, 5.0f));
  scene.frames.push_back(frame_at(xr, rotation_matrix(right_orientation(shot.pose)), length, 5.0f));
  scene.markers.push_back(marker(xl, palette::black, 8.0f));
  scene.markers.push_back(marker(xr, palette::black, 8.0f));
  if (shot.name_hands) {
    scene.labels.push_back(label("L", xl, style::kLabelSize));
    scene.labels.push_back(label("R", xr, style::kLabelSize));
  }
  const double row = 0.5 * (xl.dot(up) + xr.dot(up));
  render::Label note = label(shot.note, note_at(row), shot.note_size,
                             first_column ? palette::black : palette::gray);
  note.offset = Eigen::Vector2f(-static_cast<float>(text_width(shot.note, shot.note_size)), 0.5f * shot.note_size);
  note.placement = render::LabelPlacement::fixed;
  scene.labels.push_back(note);
  return {xl, xr};
}

// Columns of snapshots side by side in one panel, each column stacked down the screen, with a
// heading over each column; the camera (its viewing direction from the scene file) is centred on
// them and sized to hold them between `top` and `bottom` (design pixels of the panel, 1024 high:
// under the headings, above the notes). The snapshots are at least `spacing` metres apart, more
// when the columns' width leaves height to spare, so that the stacks fill the height (`spacing`
// is set to the one drawn). Returns the drawn hand positions per column and snapshot.
using Origins = std::vector<std::vector<std::pair<Vec3, Vec3>>>;
Origins draw_columns(render::Scene& scene, const std::vector<std::vector<Snapshot>>& columns,
                     const std::vector<std::string>& headings, double length, double& spacing, double aspect,
                     double top, double bottom) {
  render::Camera& cam = scene.camera;
  const Vec3 right = cam.right(), up = cam.up(), forward = cam.forward();
  const auto screen = [&](const Vec3& x) { return Eigen::Vector2d(x.dot(right), x.dot(up)); };
  // The bounds of each column on the screen (hands and frames), stacked `step` apart but not moved
  // sideways; the columns may be at different places of the workspace (the new location).
  const std::size_t n_columns = columns.size();
  std::vector<Eigen::Vector2d> lo(n_columns), hi(n_columns);
  double depth = 0.0;
  std::size_t rows = 0;
  const auto bounds = [&](double step) {
    depth = 0.0;
    int count = 0;
    for (std::size_t j = 0; j < n_columns; ++j) {
      lo[j] = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
      hi[j] = -lo[j];
      rows = std::max(rows, columns[j].size());
      for (std::size_t k = 0; k < columns[j].size(); ++k)
        for (const Vec3& x : {left_position(columns[j][k].pose), right_position(columns[j][k].pose)}) {
          const Eigen::Vector2d c = screen(x) - Eigen::Vector2d(0, static_cast<double>(k) * step);
          lo[j] = lo[j].cwiseMin(c - Eigen::Vector2d::Constant(length));
          hi[j] = hi[j].cwiseMax(c + Eigen::Vector2d::Constant(length));
          depth += x.dot(forward);
          ++count;
        }
    }
    depth /= std::max(count, 1);
    Eigen::Vector2d size = Eigen::Vector2d::Zero();
    for (std::size_t j = 0; j < n_columns; ++j) size = size.cwiseMax(hi[j] - lo[j]);
    return size;
  };
  Eigen::Vector2d size = bounds(spacing);
  // Sizes in units of the view's height V (the panel is aspect V wide): room for the notes (0.17 V)
  // left of each column, margins; the stacks between top and bottom. V is the least that holds
  // the columns; spare width spreads them, spare height the snapshots.
  const double n = static_cast<double>(n_columns);
  const double band = (bottom - top) / 1024.0;
  const double view = std::max(n * size.x() / std::max(aspect - 0.17 * n - 0.06, 0.1), size.y() / band);
  if (rows > 1 && size.y() < band * view) {
    spacing += (band * view - size.y()) / static_cast<double>(rows - 1);
    size = bounds(spacing);
  }
  const double column_step = (aspect * view - 0.06 * view) / n;
  const auto world = [&](double r, double u) { return Vec3(r * right + u * up + depth * forward); };
  // The picture's frame in screen coordinates: [0, aspect V] x [-V, 0], the top at 0.
  cam.target = world(0.5 * aspect * view, -0.5 * view);
  if (cam.orthographic) cam.ortho_height = view;
  else cam.distance = 0.5 * view / std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  const double content_top = -top / 1024.0 * view;

  Origins origins(columns.size());
  for (std::size_t j = 0; j < columns.size(); ++j) {
    // The column's slot: notes from its left edge, then the hands, centred in what is left.
    const double slot = 0.02 * view + static_cast<double>(j) * column_step;
    const double column_left = slot + 0.17 * view + 0.5 * (column_step - 0.17 * view - (hi[j].x() - lo[j].x()));
    const Vec3 place = (column_left - lo[j].x()) * right + (content_top - hi[j].y()) * up;
    if (j < headings.size())
      style::add_heading_at(scene, headings[j], static_cast<float>(std::max(slot / view * 1024.0, double{style::kMargin})));
    for (std::size_t k = 0; k < columns[j].size(); ++k) {
      const Vec3 shift = place - static_cast<double>(k) * spacing * up;
      origins[j].push_back(draw_snapshot(scene, columns[j][k], shift, length,
                                         [&](double row) { return world(column_left - 0.015 * view, row); },
                                         j == 0));
    }
  }
  return origins;
}

}  // namespace

Figure build_fig8a(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const BimanualData data = read_bimanual_data(p);
  const double length = number_or(p, "axis_length", 0.08, 0.005, 1.0);
  const double sigma = number_or(p, "ellipsoid_sigma", 1.0, 0.1, 5.0);
  const Estimate<Bimanual> fit = fit_bimanual_model(data.demonstrations);
  const PoseModelSummary s = summarize_pose_model(fit.gaussian);

  render::Scene scene = make_panel(config, figure_title(config, "the pose Gaussian on ℬ projected on the two hands"));
  scene.sphere.visible = false;
  if (!config.contains("camera")) scene.camera = default_pose_camera(0.5 * (s.left.mean_position + s.right.mean_position));
  if (p.contains("show_demonstrations") ? p["show_demonstrations"].as_bool() : true) {
    for (const Demonstration& d : data.demonstrations) {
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
  style::add_notes(scene, {"thin gray: the hands' paths in the " + std::to_string(data.demonstrations.size()) +
                               " demonstrations; gray ellipsoids: 1 σ of the positions x_L, x_R about their means",
                           "frames: the mean orientations, x_1 red, x_2 green, x_3 blue; coloured ellipses: 1 σ of "
                           "the axis tips (the left hand's x_2, x_3 tips move along one line: their ellipses are flat)"},
                   2048.0);

  Figure fig = make_figure(config, std::move(scene),
                           "The pose Gaussian on R3 x S3 x R3 x S3 projected on the two "
                           "end-effectors (Fig. 8a): position ellipsoids, mean "
                           "orientations, covariance ellipses at the axis tips.");
  fig.numbers.set("data", data.path);
  fig.numbers.set("demonstrations", static_cast<int>(data.demonstrations.size()));
  fig.numbers.set("axis_length_m", length);
  fig.numbers.set("ellipsoid_sigma", sigma);
  fig.numbers.set("tip_ellipse_smallest_drawn_semi_axis_m", kMinDrawnSemiAxis);
  fig.numbers.set("axis_colours", "x1 red, x2 green, x3 blue (the paper's text names both this "
                                  "and x2 blue, x3 green)");
  fig.numbers.set("summary", bimanual::to_json(s));
  fig.numbers.set("left_drawn", hand_numbers(s.left, length, sigma));
  fig.numbers.set("right_drawn", hand_numbers(s.right, length, sigma));
  fig.aspect = 2.0;
  frame_panels(fig, {0});
  record_convergence(fig, "MLE", "the Gaussian on ℬ of all 1,800 poses", {fit.report},
                     kBimanualMleNote);
  return fig;
}

namespace {

// Fig. 6's third column: a reproduction outside the demonstrated area, by the Gaussian fitted to
// every demonstration; the generator's demonstration at the new location supplies the inputs and
// the reference q_R.
struct NewLocation {
  Vec3 place{0.92, -0.30, 0.10};
  int seed = 6;
  Demonstration demo;
  Reproduction reproduction;
  double error = 0.0;         // its mean rotation error
  double inside_error = 0.0;  // the same model's over the demonstrated area
  double beyond = 0.0;        // metres outside the demonstrated locations' bounding box
};

NewLocation reproduce_at_new_location(const json::Value& p, const BimanualData& data) {
  NewLocation n;
  if (const json::Value* v = p.find("new_location")) n.place = read_vector(*v, 3);
  if (p.contains("new_location_seed")) n.seed = read_integer_in(p["new_location_seed"], 0, 1 << 30);
  n.demo = generate_pouring_demonstration_at(n.place, static_cast<std::uint64_t>(n.seed), 1000, -1);
  const Estimate<Bimanual> full = fit_bimanual_model(data.demonstrations);
  const RightOrientationModel full_model(full.gaussian);
  n.reproduction = reproduce(full_model, n.demo);
  for (double e : n.reproduction.rotation_error)
    n.error += e / static_cast<double>(n.reproduction.rotation_error.size());
  std::vector<const Demonstration*> all;
  for (const Demonstration& d : data.demonstrations) all.push_back(&d);
  n.inside_error = mean_rotation_error(full_model, all);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const Demonstration& d : data.demonstrations) {
    const Eigen::Vector2d c = 0.5 * (left_position(d.poses.front()) + right_position(d.poses.front())).head<2>();
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  n.beyond = (n.place.head<2>() - n.place.head<2>().cwiseMax(lo).cwiseMin(hi)).norm();
  return n;
}

// A reproduced snapshot: the reproduced pose, the reference q_R in thin gray, its error.
Snapshot reproduced_snapshot(const Pose& pose, const S3::Point& reference, double error) {
  Snapshot b;
  b.pose = pose;
  b.ghost = reference;
  b.has_ghost = true;
  char note[48];
  std::snprintf(note, sizeof note, "error %.3f rad", error);
  b.note = note;
  b.note_size = style::kSmallestText + 2.0f;
  return b;
}

// The three columns: the demonstration, its reproduction, the reproduction at the new location.
std::vector<std::vector<Snapshot>> fig6_columns(const std::vector<std::size_t>& indices, const Demonstration& demo,
                                                const Demonstration& query, const Reproduction& reproduction,
                                                const NewLocation& n) {
  std::vector<Snapshot> shown, reproduced, outside;
  for (std::size_t i : indices) {
    Snapshot a;
    a.pose = demo.poses[i];
    a.note = seconds(demo.time[i]);
    shown.push_back(a);
    reproduced.push_back(reproduced_snapshot(reproduction.reproduced[i], right_orientation(query.poses[i]),
                                             reproduction.rotation_error[i]));
  }
  for (std::size_t i : indices) {
    outside.push_back(reproduced_snapshot(n.reproduction.reproduced[std::min(i, n.reproduction.reproduced.size() - 1)],
                                          right_orientation(n.demo.poses[std::min(i, n.demo.poses.size() - 1)]),
                                          n.reproduction.rotation_error[std::min(i, n.reproduction.rotation_error.size() - 1)]));
  }
  shown.front().name_hands = reproduced.front().name_hands = outside.front().name_hands = true;
  return {shown, reproduced, outside};
}

// Per snapshot: the poses, the conditioning and where the hands were drawn.
json::Value fig6_snapshots(const std::vector<std::size_t>& indices, const RightOrientationModel& model,
                           const Demonstration& demo, const Demonstration& query,
                           const Reproduction& reproduction, const Origins& drawn) {
  json::Value snapshots;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const std::size_t i = indices[k];
    const Estimate<S3> e = model.condition(query.poses[i]);
    json::Value s;
    s.set("index", static_cast<int>(i));
    s.set("t_s", demo.time[i]);
    s.set("demonstrated_pose", to_json(demo.poses[i]));
    s.set("query_x_left", to_json(left_position(query.poses[i])));
    s.set("query_q_left", to_json(left_orientation(query.poses[i])));
    s.set("query_x_right", to_json(right_position(query.poses[i])));
    s.set("demonstrated_q_right", to_json(right_orientation(demo.poses[i])));
    s.set("reproduced_q_right", to_json(right_orientation(reproduction.reproduced[i])));
    s.set("reproduced_q_right_covariance", to_json(reproduction.right_orientation_covariance[i]));
    s.set("rotation_error_rad", reproduction.rotation_error[i]);
    s.set("condition_report", to_json(e.report));
    s.set("drawn_left_origin_demonstration", to_json(drawn[0][k].first));
    s.set("drawn_right_origin_demonstration", to_json(drawn[0][k].second));
    s.set("drawn_left_origin_reproduction", to_json(drawn[1][k].first));
    s.set("drawn_right_origin_reproduction", to_json(drawn[1][k].second));
    snapshots.push_back(std::move(s));
  }
  return snapshots;
}

json::Value new_location_numbers(const NewLocation& n) {
  json::Value out;
  out.set("location_m", to_json(n.place));
  out.set("seed", n.seed);
  out.set("distance_outside_demonstrated_area_m", n.beyond);
  out.set("reference", "the demonstration the data's generator draws there (engine/bimanual/pouring_generator.hpp)");
  out.set("model", "the Gaussian fitted to every demonstration");
  out.set("mean_rotation_error_rad", n.error);
  out.set("mean_rotation_error_inside_rad", n.inside_error);
  out.set("reproduction", bimanual::to_json(n.reproduction));
  return out;
}

// The panel's headings and notes; returns the notes' top.
float fig6_text(render::Scene& scene, const Demonstration& demo, const NewLocation& n, bool leave_out,
                const Offsets& offsets, std::vector<std::string>& headings, double aspect) {
  const std::string where = "at a new location, (" + style::number(n.place.x(), 2) + ", " +
                            style::number(n.place.y(), 2) + ") m, " + style::number(100.0 * n.beyond, 0) +
                            " cm outside the demonstrated area: the Gaussian of all the demonstrations; thin gray: "
                            "the q_R the data's generator gives there; mean rotation error there " +
                            style::number(n.error, 3) + " rad, over the demonstrated area " +
                            style::number(n.inside_error, 3) + " rad";
  headings = {"demonstration " + std::to_string(demo.id) + " (location " + std::to_string(demo.location) + ")",
              "reproduction", "at a new location"};
  const std::string fitted_to = leave_out ? "the Gaussian of the other demonstrations" : "the Gaussian of all the demonstrations";
  const std::vector<std::string> notes = {
      "L: left hand (bowl), R: right hand (bottle); frames: x_1 red, x_2 green, x_3 blue; dashed: between the hands",
      "reproduction: q_R replaced by the mean of P(q_R | x_R, q_L, x_L) (" + style::eqs(16, 18) + "), " + fitted_to +
          (offsets.any() ? ", the inputs moved" : "") + "; thin gray: the demonstrated q_R",
      where};
  return style::add_notes(scene, notes, 1024.0 * aspect);
}

}  // namespace

Figure build_fig6(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const BimanualData data = read_bimanual_data(p);
  const Demonstration& demo = find_demonstration(data.demonstrations, p["demonstration"]);
  const bool leave_out = p.contains("leave_out") ? p["leave_out"].as_bool() : true;
  const double length = number_or(p, "axis_length", 0.07, 0.005, 1.0);
  const double least_spacing = number_or(p, "spacing", 0.3, 0.01, 10.0);
  double spacing = least_spacing;
  const Offsets offsets = read_offsets(p);
  const std::vector<std::size_t> indices = snapshot_indices(p.find("snapshot_times"), demo);

  const Estimate<Bimanual> fit = fit_bimanual_model(data.demonstrations, leave_out ? demo.id : -1);
  const RightOrientationModel model(fit.gaussian);
  const Demonstration query = moved(demo, offsets);
  const Reproduction reproduction = reproduce(model, query);
  const NewLocation outside = reproduce_at_new_location(p, data);

  render::Scene scene = make_panel(config, figure_title(config, "a demonstration, its reproduction, and a "
                                                                   "reproduction at a new location"));
  scene.sphere.visible = false;
  if (!config.contains("camera")) {
    scene.camera = default_pose_camera(Vec3::Zero());
    scene.camera.orthographic = true;
  }
  constexpr double kAspect = 1.5;
  std::vector<std::string> headings;
  const float notes_top = fig6_text(scene, demo, outside, leave_out, offsets, headings, kAspect);
  const double heading_bottom = style::kTitleBottom + style::kHeadingPitch + 16.0;
  const Origins drawn = draw_columns(scene, fig6_columns(indices, demo, query, reproduction, outside), headings,
                                     length, spacing, kAspect, heading_bottom + 20.0, notes_top - 24.0);
  json::Value snapshots = fig6_snapshots(indices, model, demo, query, reproduction, drawn);
  double mean_error = 0.0;
  for (double e : reproduction.rotation_error) mean_error += e / static_cast<double>(reproduction.rotation_error.size());

  Figure fig = make_figure(config, std::move(scene),
                           "A demonstration (left) beside its reproduction (right): the "
                           "right orientation replaced by the mean of "
                           "P(q_R | x_R, q_L, x_L) (Fig. 6).");
  fig.numbers.set("data", data.path);
  fig.numbers.set("demonstration_id", demo.id);
  fig.numbers.set("location", demo.location);
  fig.numbers.set("model_excludes_demonstration", leave_out);
  fig.numbers.set("axis_length_m", length);
  fig.numbers.set("snapshot_spacing_m", spacing);  // as drawn: at least parameters.spacing
  fig.numbers.set("least_snapshot_spacing_m", least_spacing);
  json::Value o;
  o.set("left_position_m", to_json(offsets.left));
  o.set("left_yaw_deg", offsets.left_yaw_deg);
  o.set("right_position_m", to_json(offsets.right));
  fig.numbers.set("input_offsets", std::move(o));
  fig.numbers.set("mean_rotation_error_rad", mean_error);
  fig.numbers.set("new_location", new_location_numbers(outside));
  fig.aspect = kAspect;
  record_convergence(fig, "MLE", "the Gaussian on ℬ of the other 17 demonstrations", {fit.report},
                     kBimanualMleNote);
  record_convergence(fig, "conditioning", "P(q_R | x_R, q_L, x_L) at every sample of the reproduction",
                     reproduction.condition_reports);
  fig.numbers.set("snapshots", std::move(snapshots));
  fig.numbers.set("reproduction", bimanual::to_json(reproduction));
  return fig;
}

}  // namespace riemlab::figures
