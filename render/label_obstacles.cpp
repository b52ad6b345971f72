// What an automatically placed label must keep clear of (label_obstacles.hpp): the visible
// markers as discs, the visible ink of the lines cut into short pixel segments, the opaque
// sphere's outline, the colour bar's box (colorbar_layout.hpp).
#include "render/label_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "render/colorbar_layout.hpp"

namespace riemlab::render {
namespace {

using Box = Eigen::AlignedBox2f;
using Vec2 = Eigen::Vector2f;

Vec2 to_vec2(const Eigen::Vector2d& p) { return p.cast<float>(); }

// At most this many pieces of ink for one picture: a camera inside the sphere or at the lines
// makes every segment thousands of pixels long (a fuzzer's Fig. 3b at distance 0.8 made millions
// of pieces, 10 s). Beyond it the pieces are longer, in proportion.
constexpr double kMaxInkPieces = 200000;

// The length of the part of the pixel segment [a, b] within `margin` of the viewport (0 when it
// misses it): Liang-Barsky clipping. A segment wholly inside has its own length.
double clipped_length(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Viewport& viewport,
                      double margin) {
  const Eigen::Vector2d lo(-margin, -margin), hi(viewport.width + margin, viewport.height + margin);
  if ((a.array() >= lo.array()).all() && (a.array() <= hi.array()).all() &&
      (b.array() >= lo.array()).all() && (b.array() <= hi.array()).all())
    return (b - a).norm();
  const Eigen::Vector2d d = b - a;
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k) {
    for (const auto& [p, q] : {std::pair{-d[k], a[k] - lo[k]}, std::pair{d[k], hi[k] - a[k]}}) {
      if (p == 0.0) {
        if (q < 0.0) return 0.0;  // parallel to this side and outside it
      } else if (p < 0.0) {
        t0 = std::max(t0, q / p);
      } else {
        t1 = std::min(t1, q / p);
      }
    }
  }
  return t1 > t0 ? (t1 - t0) * d.norm() : 0.0;
}

}  // namespace

bool point_visible(const Scene& scene, const CameraView& view, const Eigen::Vector3d& p) {
  const Eigen::Vector3d& eye = view.eye;
  if (!view.orthographic && (p - eye).dot(view.forward) <= 0.0) return false;
  const bool opaque_sphere = scene.sphere.visible && scene.sphere.color.w() >= 0.99f;
  if (!opaque_sphere) return true;
  const Ray ray = view.orthographic ? Ray{p - 100.0 * view.forward, view.forward}
                                    : Ray{eye, (p - eye).normalized()};
  const auto hit = intersect_sphere(ray);
  return !(hit && (*hit - ray.origin).norm() < (p - ray.origin).norm() - 1e-3);
}

bool point_visible(const Scene& scene, const Camera& camera, const Eigen::Vector3d& p) {
  return point_visible(scene, CameraView(camera, Viewport{}), p);
}

std::vector<MarkerDisc> visible_markers(const Scene& scene, const Camera& camera, const Viewport& viewport) {
  std::vector<MarkerDisc> out;
  const CameraView view(camera, viewport);
  for (const Marker& m : scene.markers) {
    const Eigen::Vector3d p = m.position.cast<double>();
    if (!point_visible(scene, view, p)) continue;
    const auto pixel = view.project(p);
    if (pixel) out.push_back({to_vec2(*pixel), 0.5f * m.size});
  }
  return out;
}

std::vector<InkSegment> visible_segments(const Scene& scene, const Camera& camera, const Viewport& viewport,
                                         float max_length) {
  const CameraView view(camera, viewport);
  // Every straight piece of the scene's lines, with its width in pixels and the part of its
  // length in pixels that can touch a label.
  struct Span {
    Eigen::Vector3d a, b;
    Eigen::Vector2d pa;
    float width;
    double length;
  };
  std::vector<Span> spans;
  double pieces = 0.0;
  const auto span = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, float width, bool world_width) {
    const auto pa = view.project(a), pb = view.project(b);
    if (!pa || !pb) return;
    float w = width;
    if (world_width) {
      const auto pw = view.project(a + static_cast<double>(width) * view.up);
      w = pw ? static_cast<float>((*pw - *pa).norm()) : width;
    }
    // Labels stay inside the picture and count ink within their padding (at most kPadding x the
    // largest font size, 77 px) and half its width: ink beyond that margin cannot touch one.
    const double length = clipped_length(*pa, *pb, viewport, 80.0 + w);
    if (!(length > 0.0) && (*pb - *pa).norm() > 0.0) return;  // wholly outside the picture
    spans.push_back({a, b, *pa, w, length});
    pieces += std::clamp(std::ceil(length / max_length), 1.0, 4096.0);
  };
  for (const Polyline& l : scene.polylines) {
    const std::size_t n = l.points.size();
    if (n < 2) continue;
    const bool world = l.width_unit == WidthUnit::world;
    for (std::size_t i = 0; i + 1 < n; ++i)
      span(l.points[i].cast<double>(), l.points[i + 1].cast<double>(), l.width, world);
    if (l.closed && n > 2) span(l.points[n - 1].cast<double>(), l.points[0].cast<double>(), l.width, world);
  }
  for (const Frame& f : scene.frames)
    for (int k = 0; k < 3; ++k)
      span(f.origin.cast<double>(), (f.origin + f.axes.col(k)).cast<double>(), f.width, false);
  // A tangent plane's outline (its fill is translucent: text over it reads).
  for (const TangentPlane& p : scene.tangent_planes) {
    if (!(p.border.w() > 0.0f)) continue;
    Eigen::Vector3d corners[4];
    const float signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k)
      corners[k] = (p.center + p.half_size * (signs[k][0] * p.basis.col(0) + signs[k][1] * p.basis.col(1))).cast<double>();
    for (int k = 0; k < 4; ++k) span(corners[k], corners[(k + 1) % 4], p.border_width, false);
  }

  const double step = pieces > kMaxInkPieces ? max_length * pieces / kMaxInkPieces : max_length;
  std::vector<InkSegment> out;
  for (const Span& s : spans) {
    const int n = std::clamp(static_cast<int>(std::ceil(s.length / step)), 1, 4096);
    bool prev_visible = point_visible(scene, view, s.a);
    Vec2 prev_pixel = to_vec2(s.pa);
    for (int i = 1; i <= n; ++i) {
      const Eigen::Vector3d x = s.a + (s.b - s.a) * (static_cast<double>(i) / n);
      const bool visible = point_visible(scene, view, x);
      const auto px = view.project(x);
      if (!px) break;
      if (visible && prev_visible) out.push_back({prev_pixel, to_vec2(*px), s.width});
      prev_visible = visible;
      prev_pixel = to_vec2(*px);
    }
  }
  return out;
}

std::vector<InkSegment> sphere_outline(const Scene& scene, const Camera& camera, const Viewport& viewport) {
  std::vector<InkSegment> out;
  if (!scene.sphere.visible || scene.sphere.color.w() < 0.99f) return out;
  const CameraView view(camera, viewport);
  const Eigen::Vector3d eye = camera.eye(), right = camera.right();
  const double d = eye.norm();
  if (!camera.orthographic && d <= 1.0) return out;  // inside the sphere
  const Eigen::Vector3d axis = camera.orthographic ? Eigen::Vector3d(-camera.forward()) : Eigen::Vector3d(eye / d);
  const Eigen::Vector3d centre = camera.orthographic ? Eigen::Vector3d::Zero() : Eigen::Vector3d(eye / (d * d));
  const double radius = camera.orthographic ? 1.0 : std::sqrt(1.0 - 1.0 / (d * d));
  const Eigen::Vector3d u = (right - right.dot(axis) * axis).normalized(), v = axis.cross(u);
  const float width = static_cast<float>(viewport.height) / 512.0f;  // 2 pixels at 1024 high
  constexpr int kPoints = 256;
  std::optional<Eigen::Vector2d> previous;
  for (int k = 0; k <= kPoints; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kPoints;
    const auto p = view.project(centre + radius * (std::cos(a) * u + std::sin(a) * v));
    if (p && previous) out.push_back({to_vec2(*previous), to_vec2(*p), width});
    previous = p;
  }
  return out;
}

std::optional<Box> colorbar_box(const Scene& scene, const Viewport& viewport) {
  const std::optional<ColorbarLayout> c = colorbar_layout(scene, viewport);
  if (!c) return std::nullopt;
  return c->box;
}

}  // namespace riemlab::render
