// Fig. 6's snapshots drawn (pose_snapshots.hpp): each pose's frames, markers, names and note, and
// the columns of them fitted into the panel.
#include "scenes/figures/pose_snapshots.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "scenes/figures/bimanual_common.hpp"
#include "scenes/figures/canvas.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/bimanual/figure_data.hpp"

namespace riemlab::figures::detail {
namespace {

using Vec3 = Eigen::Vector3d;
using namespace riemlab::bimanual;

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

// The bounds of each column on the screen (hands and frames), its snapshots stacked `step` apart
// but not moved sideways; the columns may be at different places of the workspace (the new
// location).
struct ColumnBounds {
  std::vector<Eigen::Vector2d> lo, hi;            // per column
  double depth = 0.0;                             // the hands' mean depth along the view
  std::size_t rows = 0;                           // the most snapshots of a column
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // the largest column's extent
};

ColumnBounds column_bounds(const render::Camera& cam, const std::vector<std::vector<Snapshot>>& columns,
                           double length, double step) {
  const Vec3 right = cam.right(), up = cam.up(), forward = cam.forward();
  const auto screen = [&](const Vec3& x) { return Eigen::Vector2d(x.dot(right), x.dot(up)); };
  const std::size_t n_columns = columns.size();
  ColumnBounds b{std::vector<Eigen::Vector2d>(n_columns), std::vector<Eigen::Vector2d>(n_columns)};
  int count = 0;
  for (std::size_t j = 0; j < n_columns; ++j) {
    b.lo[j] = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    b.hi[j] = -b.lo[j];
    b.rows = std::max(b.rows, columns[j].size());
    for (std::size_t k = 0; k < columns[j].size(); ++k)
      for (const Vec3& x : {left_position(columns[j][k].pose), right_position(columns[j][k].pose)}) {
        const Eigen::Vector2d c = screen(x) - Eigen::Vector2d(0, static_cast<double>(k) * step);
        b.lo[j] = b.lo[j].cwiseMin(c - Eigen::Vector2d::Constant(length));
        b.hi[j] = b.hi[j].cwiseMax(c + Eigen::Vector2d::Constant(length));
        b.depth += x.dot(forward);
        ++count;
      }
  }
  b.depth /= std::max(count, 1);
  for (std::size_t j = 0; j < n_columns; ++j) b.size = b.size.cwiseMax(b.hi[j] - b.lo[j]);
  return b;
}

}  // namespace

Origins draw_columns(render::Scene& scene, const std::vector<std::vector<Snapshot>>& columns,
                     const std::vector<std::string>& headings, double length, double& spacing, double aspect,
                     double top, double bottom) {
  render::Camera& cam = scene.camera;
  const Vec3 right = cam.right(), up = cam.up(), forward = cam.forward();
  ColumnBounds b = column_bounds(cam, columns, length, spacing);
  // Sizes in units of the view's height V (the panel is aspect V wide): room for the notes (0.17 V)
  // left of each column, margins; the stacks between top and bottom. V is the least that holds
  // the columns; spare width spreads them, spare height the snapshots.
  const double n = static_cast<double>(columns.size());
  const double band = (bottom - top) / 1024.0;
  const double view = std::max(n * b.size.x() / std::max(aspect - 0.17 * n - 0.06, 0.1), b.size.y() / band);
  if (b.rows > 1 && b.size.y() < band * view) {
    spacing += (band * view - b.size.y()) / static_cast<double>(b.rows - 1);
    b = column_bounds(cam, columns, length, spacing);
  }
  const double column_step = (aspect * view - 0.06 * view) / n;
  const auto world = [&](double r, double u) { return Vec3(r * right + u * up + b.depth * forward); };
  // The picture's frame in screen coordinates: [0, aspect V] x [-V, 0], the top at 0.
  cam.target = world(0.5 * aspect * view, -0.5 * view);
  if (cam.orthographic) cam.ortho_height = view;
  else cam.distance = 0.5 * view / std::tan(cam.fov_deg * std::numbers::pi / 360.0);
  const double content_top = -top / 1024.0 * view;

  Origins origins(columns.size());
  for (std::size_t j = 0; j < columns.size(); ++j) {
    // The column's slot: notes from its left edge, then the hands, centred in what is left.
    const double slot = 0.02 * view + static_cast<double>(j) * column_step;
    const double column_left = slot + 0.17 * view + 0.5 * (column_step - 0.17 * view - (b.hi[j].x() - b.lo[j].x()));
    const Vec3 place = (column_left - b.lo[j].x()) * right + (content_top - b.hi[j].y()) * up;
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

}  // namespace riemlab::figures::detail
