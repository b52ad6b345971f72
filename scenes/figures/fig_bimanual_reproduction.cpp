// Fig. 6, the bimanual poses of Sec. IV in 3-D (metres, the robot's base frame: x forward, y to
// the robot's left, z up): snapshots of a demonstration (left column) beside its reproduction
// (middle column): the same left pose and right position, the right orientation replaced by the
// mean of P(q_R | x_R, q_L, x_L) (eqs. 16-18). The reproduction's inputs can be moved (offsets of
// x_L and x_R, a turn of q_L about the vertical) to see q_R adapt (Sec. IV: "the orientation of
// the right hand correctly adapts to the position of the right hand and the pose of the left
// hand"). Right column: a reproduction at a location outside the demonstrated area ("This
// behavior generalizes outside the demonstration area"), the inputs and the reference q_R drawn
// by the data's generator there, with its error (bimanual_new_location.hpp). The snapshots are
// drawn by pose_snapshots.hpp.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "scenes/figures/bimanual_common.hpp"
#include "scenes/figures/bimanual_new_location.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/pose_snapshots.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pose_model.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;
using namespace riemlab::bimanual;
using detail::NewLocation;
using detail::NewLocationPlace;
using detail::Origins;
using detail::Snapshot;
using detail::default_pose_camera;
using detail::draw_columns;
using detail::new_location_numbers;
using detail::number_or;
using detail::read_new_location;
using detail::reproduce_at_new_location;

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

// The index in `demos` of the demonstration whose id is v.
std::size_t find_demonstration(const std::vector<Demonstration>& demos, const json::Value& v) {
  const int id = v.integer();
  for (std::size_t i = 0; i < demos.size(); ++i)
    if (demos[i].id == id) return i;
  throw json::TypeError(v.path() + ": no demonstration with id " + std::to_string(id) + " (the data hold " +
                        std::to_string(demos.size()) + ")");
}

std::vector<double> read_snapshot_times(const json::Value* v) {
  std::vector<double> times = {0.5, 3.0, 4.0, 5.0, 6.0, 7.0, 9.5};
  if (v) times = v->numbers();
  if (times.empty() || times.size() > 12)
    throw json::TypeError((v ? v->path() : std::string("snapshot_times")) + ": expected 1 to 12 snapshot times (s)");
  return times;
}

// The samples of d nearest to `times`.
std::vector<std::size_t> snapshot_indices(const std::vector<double>& times, const Demonstration& d) {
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

// Fig. 6: {"data": CSV path, "demonstration": id, "leave_out": bool (true), "snapshot_times":
// [s, ...] (1 to 12), "axis_length": 0.005-1 (0.07), "spacing": 0.01-10 (0.3), "left_offset_x/y/z",
// "right_offset_x/y/z": -1-1 (0), "left_yaw_deg": -180-180 (0), "new_location": [x, y, z] (m),
// "new_location_seed": 0-2^30 (6)}.
struct BimanualReproductionParameters final : FigureParametersOf<BimanualReproductionParameters> {
  FigureHeader header;
  std::shared_ptr<const BimanualData> data;
  int demonstration = 0;          // its id
  std::size_t demo_index = 0;     // and its index in data->demonstrations
  bool leave_out = true;          // the model fitted without it
  std::vector<double> snapshot_times;
  double length = 0.07;           // axis_length
  double least_spacing = 0.3;     // spacing
  Offsets offsets;
  NewLocationPlace new_location;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.scalar(parameter_path("demonstration"), static_cast<double>(demonstration));
    v.toggle(parameter_path("leave_out"), leave_out);
    v.scalar(parameter_path("axis_length"), length);
    v.scalar(parameter_path("spacing"), least_spacing);
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) v.scalar(parameter_path("left_offset_" + std::string(axes[i])), offsets.left[i]);
    v.scalar(parameter_path("left_yaw_deg"), offsets.left_yaw_deg);
    for (int i = 0; i < 3; ++i) v.scalar(parameter_path("right_offset_" + std::string(axes[i])), offsets.right[i]);
    if (new_location.seed_given) v.scalar(parameter_path("new_location_seed"), static_cast<double>(new_location.seed));
  }
};

}  // namespace

std::unique_ptr<FigureParameters> read_fig6(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<BimanualReproductionParameters>();
  out->header = read_header(config);
  out->data = read_bimanual_data(p);
  out->demo_index = find_demonstration(out->data->demonstrations, p["demonstration"]);
  out->demonstration = out->data->demonstrations[out->demo_index].id;
  if (p.contains("leave_out")) out->leave_out = p["leave_out"].as_bool();
  out->length = number_or(p, "axis_length", 0.07, 0.005, 1.0);
  out->least_spacing = number_or(p, "spacing", 0.3, 0.01, 10.0);
  out->offsets = read_offsets(p);
  out->snapshot_times = read_snapshot_times(p.find("snapshot_times"));
  out->new_location = read_new_location(p);
  return out;
}

Figure BimanualReproductionParameters::build() const {
  const Demonstration& demo = data->demonstrations[demo_index];
  double spacing = least_spacing;
  const std::vector<std::size_t> indices = snapshot_indices(snapshot_times, demo);

  const Estimate<Bimanual> fit = fit_bimanual_model(data->demonstrations, leave_out ? demo.id : -1);
  const RightOrientationModel model(fit.gaussian);
  const Demonstration query = moved(demo, offsets);
  const Reproduction reproduction = reproduce(model, query);
  const NewLocation outside = reproduce_at_new_location(new_location, *data);

  render::Scene scene = make_panel(header, figure_title(header, "a demonstration, its reproduction, and a "
                                                                   "reproduction at a new location"));
  scene.sphere.visible = false;
  if (!header.camera) {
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

  Figure fig = make_figure(header, std::move(scene),
                           "A demonstration (left) beside its reproduction (right): the "
                           "right orientation replaced by the mean of "
                           "P(q_R | x_R, q_L, x_L) (Fig. 6).");
  fig.numbers.set("data", data->path);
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
  record_convergence(fig, "MLE", fitted_demonstrations(*data, leave_out), {fit.report},
                     kBimanualMleNote);
  record_convergence(fig, "conditioning", "P(q_R | x_R, q_L, x_L) at every sample of the reproduction",
                     reproduction.condition_reports);
  fig.numbers.set("snapshots", std::move(snapshots));
  fig.numbers.set("reproduction", bimanual::to_json(reproduction));
  return fig;
}

}  // namespace riemlab::figures
