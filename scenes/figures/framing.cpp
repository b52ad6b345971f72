#include "scenes/figures/framing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/figures/figure_renderer.hpp"
#include "scenes/figures/figure_style.hpp"
#include "render/label_layout.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::figures {
namespace {

using Box = Eigen::AlignedBox2f;

// Space kept between the drawing and the text bands or the colour bar.
constexpr float kGap = 14.0f;

// Points on the unit sphere (a Fibonacci set), for the outline of an ellipsoid.
std::vector<Eigen::Vector3d> sphere_points(int count) {
  std::vector<Eigen::Vector3d> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count, r = std::sqrt(1.0 - z * z);
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

double half_height_tangent(const render::Camera& c) { return std::tan(c.fov_deg * std::numbers::pi / 360.0); }

// Zooms the view by `z` about the picture's centre: the field of view's tangent, or the
// orthographic height, divided by z.
void zoom(render::Camera& c, double z) {
  if (c.orthographic) c.ortho_height /= z;
  else c.fov_deg = 2.0 * std::atan(half_height_tangent(c) / z) * 180.0 / std::numbers::pi;
}

// Moves what is drawn at the target's depth by `pixels` (x right, y down) in `viewport`.
void shift(render::Camera& c, const Eigen::Vector2f& pixels, const render::Viewport& viewport) {
  const double per_unit = c.orthographic ? viewport.height / c.ortho_height
                                         : viewport.height / (2.0 * c.distance * half_height_tangent(c));
  c.target += (-pixels.x() * c.right() + pixels.y() * c.up()) / per_unit;
}

render::Viewport design_viewport(const Figure& f, int panel) {
  const int height = static_cast<int>(std::lround(f.design_height));
  const int width = static_cast<int>(std::lround(f.design_height * f.aspect));
  return panel_rect(f, panel, width, height).viewport;
}

}  // namespace

Box free_area(const render::Scene& panel, const render::Viewport& viewport) {
  const float w = static_cast<float>(viewport.width), h = static_cast<float>(viewport.height);
  float top = style::kMargin, bottom = h - style::kMargin;
  for (const render::Label& l : panel.labels) {
    if (l.anchor_world) continue;  // text placed in pixels: titles, headings, notes
    const render::TextLayout t = render::layout_text(l.text, l.size);
    const float line_top = l.pixel.y() + l.offset.y() - l.size;
    const float y0 = line_top + t.top, y1 = line_top + t.bottom;
    if (y1 < 0.4f * h) top = std::max(top, y1 + kGap);
    else if (y0 > 0.6f * h) bottom = std::min(bottom, y0 - kGap);
  }
  float right = w - style::kMargin;
  if (const auto bar = render::colorbar_box(panel, viewport)) right = std::min(right, bar->min().x() - 2.0f * kGap);
  return Box(Eigen::Vector2f(style::kMargin, top), Eigen::Vector2f(std::max(right, style::kMargin + 1.0f),
                                                                     std::max(bottom, top + 1.0f)));
}

std::optional<Box> drawing_box(const render::Scene& panel, const render::Viewport& viewport) {
  const render::CameraView view(panel.camera, viewport);
  Box box;
  bool whole = true;  // every point in front of the eye
  const auto add = [&](const Eigen::Vector3d& x, double radius) {
    const auto p = view.project(x);
    if (!p || !p->allFinite()) {
      whole = false;
      return;
    }
    const Eigen::Vector2f q = p->cast<float>();
    box.extend(q - Eigen::Vector2f::Constant(static_cast<float>(radius)));
    box.extend(q + Eigen::Vector2f::Constant(static_cast<float>(radius)));
  };
  // An eye inside the sphere sees it all around: it has no outline to fit.
  if (panel.sphere.visible && !panel.camera.orthographic && panel.camera.eye().norm() <= 1.0 + 1e-9) return std::nullopt;
  if (panel.sphere.visible) {
    // The outline: where rays from the eye graze the unit sphere (the circle of points x with
    // x . eye = 1), or the great circle across the view for an orthographic camera.
    const Eigen::Vector3d eye = panel.camera.eye(), right = panel.camera.right();
    const double d = eye.norm();
    const Eigen::Vector3d centre = panel.camera.orthographic || d <= 1.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(eye / (d * d));
    const double radius = panel.camera.orthographic || d <= 1.0 ? 1.0 : std::sqrt(1.0 - 1.0 / (d * d));
    const Eigen::Vector3d axis = panel.camera.orthographic ? Eigen::Vector3d(-panel.camera.forward()) : Eigen::Vector3d(eye / d);
    const Eigen::Vector3d u = (right - right.dot(axis) * axis).normalized(), v = axis.cross(u);
    for (int k = 0; k < 180; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 180.0;
      add(centre + radius * (std::cos(a) * u + std::sin(a) * v), 1.0);
    }
  }
  for (const render::Polyline& l : panel.polylines) {
    if (l.color.w() <= 0.0f) continue;
    const double half = l.width_unit == render::WidthUnit::pixels ? 0.5 * l.width : 0.0;
    for (const Eigen::Vector3f& p : l.points) add(p.cast<double>(), half);
  }
  for (const render::Marker& m : panel.markers) add(m.position.cast<double>(), 0.5 * m.size);
  for (const render::TangentPlane& p : panel.tangent_planes)
    for (const float a : {-1.0f, 1.0f})
      for (const float b : {-1.0f, 1.0f})
        add((p.center + p.half_size * (a * p.basis.col(0) + b * p.basis.col(1))).cast<double>(), 0.5 * p.border_width);
  for (const render::Frame& f : panel.frames) {
    add(f.origin.cast<double>(), 0.5 * f.width);
    for (int k = 0; k < 3; ++k) add((f.origin + f.axes.col(k)).cast<double>(), 0.5 * f.width);
  }
  static const std::vector<Eigen::Vector3d> shell = sphere_points(200);
  for (const render::Ellipsoid& e : panel.ellipsoids)
    for (const Eigen::Vector3d& x : shell) add(e.center.cast<double>() + e.transform.cast<double>() * x, 1.0);
  if (!whole || box.isEmpty() || !box.sizes().allFinite()) return std::nullopt;
  return box;
}

// Whether a camera is one the renderer can draw with (render/scene.hpp's limits) and within
// `reach` of where it started: a framing that would leave them is not used.
bool drawable(const render::Camera& c, const render::Camera& start) {
  const double reach = 4.0 * std::max(start.distance, 1.0);
  return c.target.allFinite() && c.target.cwiseAbs().maxCoeff() <= render::kMaxWorldCoordinate &&
         (c.target - start.target).norm() <= reach && std::isfinite(c.fov_deg) && c.fov_deg >= 1.0 &&
         c.fov_deg <= 150.0 && std::isfinite(c.ortho_height) && c.ortho_height >= render::kMinOrthoHeight &&
         c.ortho_height <= render::kMaxOrthoHeight;
}

void frame_panels(Figure& figure, const std::vector<int>& which, bool same_area) {
  if (which.empty()) return;
  std::vector<render::Camera> original;
  for (int i : which) original.push_back(figure.panels.at(static_cast<std::size_t>(i)).camera);
  std::vector<render::Viewport> viewports;
  std::vector<Box> areas;
  for (int i : which) {
    viewports.push_back(design_viewport(figure, i));
    areas.push_back(free_area(figure.panels.at(static_cast<std::size_t>(i)), viewports.back()));
  }
  if (same_area) {
    float top = areas.front().min().y(), bottom = areas.front().max().y();
    for (const Box& a : areas) {
      top = std::max(top, a.min().y());
      bottom = std::min(bottom, a.max().y());
    }
    for (Box& a : areas) {
      a.min().y() = top;
      a.max().y() = std::max(bottom, top + 1.0f);
    }
  }
  // Each panel fitted on its own: a few rounds of zoom and shift (a shift moves near and far
  // points a little differently in perspective, and so changes the box).
  const auto fit = [&](std::size_t k, bool zooming) {
    render::Camera& camera = figure.panels[static_cast<std::size_t>(which[k])].camera;
    for (int round = 0; round < 6; ++round) {
      const auto box = drawing_box(figure.panels[static_cast<std::size_t>(which[k])], viewports[k]);
      if (!box || box->sizes().minCoeff() <= 0.0f) return;
      if (zooming) {
        const Eigen::Vector2f room = areas[k].sizes(), size = box->sizes();
        zoom(camera, std::clamp(std::min(room.x() / size.x(), room.y() / size.y()), 0.25f, 4.0f));
      }
      const auto moved = drawing_box(figure.panels[static_cast<std::size_t>(which[k])], viewports[k]);
      if (!moved) return;
      shift(camera, areas[k].center() - moved->center(), viewports[k]);
    }
  };
  for (std::size_t k = 0; k < which.size(); ++k) fit(k, true);
  // One zoom for all: the least any panel needs (its view the widest), then each re-centred.
  double widest = 0.0;
  for (int i : which) {
    const render::Camera& c = figure.panels[static_cast<std::size_t>(i)].camera;
    widest = std::max(widest, c.orthographic ? c.ortho_height : half_height_tangent(c));
  }
  for (std::size_t k = 0; k < which.size(); ++k) {
    render::Camera& c = figure.panels[static_cast<std::size_t>(which[k])].camera;
    if (c.orthographic) c.ortho_height = widest;
    else c.fov_deg = 2.0 * std::atan(widest) * 180.0 / std::numbers::pi;
    fit(k, false);
  }
  // A drawing that cannot be framed (the eye inside the sphere, points behind it, a fit beyond
  // the renderer's limits) keeps the scene file's cameras, all of them.
  bool usable = true;
  for (std::size_t k = 0; k < which.size(); ++k)
    usable = usable && drawable(figure.panels[static_cast<std::size_t>(which[k])].camera, original[k]) &&
             drawing_box(figure.panels[static_cast<std::size_t>(which[k])], viewports[k]).has_value();
  if (!usable)
    for (std::size_t k = 0; k < which.size(); ++k) figure.panels[static_cast<std::size_t>(which[k])].camera = original[k];
}

}  // namespace riemlab::figures
