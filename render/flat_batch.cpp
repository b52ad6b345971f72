#include "render/flat_batch.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace riemlab::render {
namespace {

Eigen::Vector2d perpendicular(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

// Splits a polyline into dashes by world arc length: on for `dash`, off for `gap`, from the start.
// At most kMaxDashesPerLine dashes: a longer pattern is stretched by one factor. The switch
// points are computed from their index (j periods, plus the dash), never by adding up tiny
// lengths, so the loop advances whatever the sizes. A segment without a finite length (a point
// at infinity) ends the dash it is in.
std::vector<std::vector<Eigen::Vector3f>> dashes(const std::vector<Eigen::Vector3f>& points,
                                                 float dash, float gap) {
  if (points.size() < 2 || !(dash > 0.0f) || !(gap > 0.0f)) return {points};
  const auto length_of = [&](std::size_t i) {
    return (points[i + 1].cast<double>() - points[i].cast<double>()).norm();
  };
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double length = length_of(i);
    if (std::isfinite(length)) total += length;
  }
  double on_length = dash, period = static_cast<double>(dash) + gap;
  if (total / period > kMaxDashesPerLine) {
    const double stretch = total / period / kMaxDashesPerLine;
    on_length *= stretch;
    period *= stretch;
  }
  std::vector<std::vector<Eigen::Vector3f>> out;
  std::vector<Eigen::Vector3f> current = {points.front()};
  bool on = true;
  double j = 0.0;  // the period the arc length s is in
  double s = 0.0;
  const auto next_switch = [&] { return on ? j * period + on_length : (j + 1.0) * period; };
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d a = points[i].cast<double>(), b = points[i + 1].cast<double>();
    const double length = length_of(i);
    if (!std::isfinite(length)) {
      if (on && current.size() >= 2) out.push_back(std::move(current));
      current.clear();
      if (on && b.allFinite()) current = {points[i + 1]};
      continue;
    }
    if (length <= 0.0) continue;
    for (double at = next_switch(); at < s + length; at = next_switch()) {
      const Eigen::Vector3f p = (a + (b - a) * ((at - s) / length)).cast<float>();
      if (on) {
        current.push_back(p);
        if (current.size() >= 2) out.push_back(std::move(current));
        current.clear();
      } else {
        current = {p};
        j += 1.0;
      }
      on = !on;
    }
    if (on) current.push_back(points[i + 1]);
    s += length;
  }
  if (on && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

}  // namespace

FlatBatch::FlatBatch(const Camera& camera, const Viewport& viewport)
    : camera_(camera),
      viewport_(viewport),
      view_projection_(camera.view_projection(viewport)),
      eye_(camera.eye()) {}

FlatBatch::Projected FlatBatch::project(const Eigen::Vector3f& world, float lift) const {
  Eigen::Vector3d p = world.cast<double>();
  if (lift != 0.0f) {
    const Eigen::Vector3d towards_eye =
        camera_.orthographic ? Eigen::Vector3d(-camera_.forward()) : (eye_ - p).normalized();
    p += static_cast<double>(lift) * towards_eye;
  }
  const Eigen::Vector4d clip = view_projection_ * p.homogeneous();
  Projected out;
  out.visible = clip.w() > 1e-9 && clip.allFinite();  // a point at infinity breaks the line
  if (!out.visible) return out;
  out.pixel = {(clip.x() / clip.w() + 1.0) * 0.5 * viewport_.width,
               (1.0 - clip.y() / clip.w()) * 0.5 * viewport_.height};
  out.z = clip.z();
  out.w = clip.w();
  return out;
}

Eigen::Vector4f FlatBatch::to_clip(const Eigen::Vector2d& pixel, double z, double w) const {
  const double x_ndc = 2.0 * pixel.x() / viewport_.width - 1.0;
  const double y_ndc = 1.0 - 2.0 * pixel.y() / viewport_.height;
  return Eigen::Vector4d(x_ndc * w, y_ndc * w, z, w).cast<float>();
}

double FlatBatch::pixels_per_world(double w) const {
  if (camera_.orthographic) return viewport_.height / camera_.ortho_height;
  const double t = std::tan(camera_.fov_deg * std::numbers::pi / 360.0);
  return viewport_.height / (2.0 * t * w);
}

void FlatBatch::add_triangle(const FlatVertex& a, const FlatVertex& b, const FlatVertex& c) {
  vertices_.push_back(a);
  vertices_.push_back(b);
  vertices_.push_back(c);
}

void FlatBatch::add_strip(const std::vector<Projected>& points,
                          const std::vector<double>& half_widths, bool closed,
                          const Color& color) {
  const std::size_t n = points.size();
  if (n < 2) return;
  const auto direction = [&](std::size_t i, std::size_t j) {
    const Eigen::Vector2d d = points[j].pixel - points[i].pixel;
    const double length = d.norm();
    return length > 1e-9 ? Eigen::Vector2d(d / length) : Eigen::Vector2d(1.0, 0.0);
  };
  // Offset (miter) at each point.
  std::vector<Eigen::Vector2d> offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = i > 0 || closed;
    const bool has_next = i + 1 < n || closed;
    const Eigen::Vector2d n_prev =
        has_prev ? perpendicular(direction(i > 0 ? i - 1 : n - 1, i)) : Eigen::Vector2d::Zero();
    const Eigen::Vector2d n_next =
        has_next ? perpendicular(direction(i, i + 1 < n ? i + 1 : 0)) : Eigen::Vector2d::Zero();
    Eigen::Vector2d miter = n_prev + n_next;
    if (miter.norm() < 1e-6) miter = has_next ? n_next : n_prev;
    miter.normalize();
    const Eigen::Vector2d reference = has_next ? n_next : n_prev;
    const double cosine = std::max(miter.dot(reference), 0.5);  // miter limit 2
    offsets[i] = miter * (half_widths[i] / cosine);
  }
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t i = s, j = (s + 1) % n;
    const FlatVertex a{to_clip(points[i].pixel + offsets[i], points[i].z, points[i].w), color};
    const FlatVertex b{to_clip(points[i].pixel - offsets[i], points[i].z, points[i].w), color};
    const FlatVertex c{to_clip(points[j].pixel + offsets[j], points[j].z, points[j].w), color};
    const FlatVertex d{to_clip(points[j].pixel - offsets[j], points[j].z, points[j].w), color};
    add_triangle(a, b, c);
    add_triangle(b, d, c);
  }
}

void FlatBatch::add_polyline(const Polyline& line, float lift) {
  if (line.points.size() < 2 || !(line.width > 0.0f)) return;
  std::vector<Eigen::Vector3f> points = line.points;
  bool closed = line.closed;
  std::vector<std::vector<Eigen::Vector3f>> pieces;
  if (line.dashed) {
    if (closed) points.push_back(points.front());
    pieces = dashes(points, line.dash_length, line.gap_length);
    closed = false;
  } else {
    pieces.push_back(std::move(points));
  }
  for (const auto& piece : pieces) {
    // Runs of visible points, without repeats in screen space.
    std::vector<Projected> run;
    std::vector<double> widths;
    const auto flush = [&](bool closing) {
      if (run.size() >= 2) add_strip(run, widths, closing, line.color);
      run.clear();
      widths.clear();
    };
    bool broken = false;
    for (const Eigen::Vector3f& p : piece) {
      const Projected q = project(p, lift);
      if (!q.visible) {
        flush(false);
        broken = true;
        continue;
      }
      if (!run.empty() && (q.pixel - run.back().pixel).norm() < 1e-3) continue;
      run.push_back(q);
      const double half = 0.5 * (line.width_unit == WidthUnit::pixels
                                     ? line.width
                                     : line.width * pixels_per_world(q.w));
      widths.push_back(std::min(half, 0.5 * kMaxPixelSize));
    }
    if (closed && !broken && run.size() >= 2 &&
        (run.front().pixel - run.back().pixel).norm() < 1e-3) {
      run.pop_back();
      widths.pop_back();
    }
    flush(closed && !broken);
  }
}

void FlatBatch::add_marker(const Marker& marker, float lift) {
  const Projected c = project(marker.position, lift);
  if (!c.visible || !(marker.size > 0.0f)) return;
  const double r = 0.5 * std::min(static_cast<double>(marker.size), kMaxPixelSize);
  const auto vertex = [&](const Eigen::Vector2d& offset, const Color& color) {
    return FlatVertex{to_clip(c.pixel + offset, c.z, c.w), color};
  };
  const auto polygon = [&](double radius, int sides, double phase, const Color& color) {
    for (int k = 0; k < sides; ++k) {
      const double a0 = phase + 2.0 * std::numbers::pi * k / sides;
      const double a1 = phase + 2.0 * std::numbers::pi * (k + 1) / sides;
      add_triangle(vertex({0.0, 0.0}, color),
                   vertex(radius * Eigen::Vector2d(std::cos(a0), std::sin(a0)), color),
                   vertex(radius * Eigen::Vector2d(std::cos(a1), std::sin(a1)), color));
    }
  };
  const auto annulus = [&](double inner, double outer, const Color& color) {
    const int sides = 32;
    for (int k = 0; k < sides; ++k) {
      const double a0 = 2.0 * std::numbers::pi * k / sides;
      const double a1 = 2.0 * std::numbers::pi * (k + 1) / sides;
      const Eigen::Vector2d u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
      add_triangle(vertex(inner * u0, color), vertex(outer * u0, color), vertex(outer * u1, color));
      add_triangle(vertex(inner * u0, color), vertex(outer * u1, color), vertex(inner * u1, color));
    }
  };
  const auto bar = [&](const Eigen::Vector2d& along, double half_length, double half_width,
                       const Color& color) {
    const Eigen::Vector2d across = perpendicular(along) * half_width;
    const Eigen::Vector2d a = along * half_length;
    add_triangle(vertex(-a - across, color), vertex(a - across, color), vertex(a + across, color));
    add_triangle(vertex(-a - across, color), vertex(a + across, color), vertex(-a + across, color));
  };
  const bool outlined = marker.outline.w() > 0.0f;
  const double border = std::max(1.0, 0.15 * r);
  switch (marker.shape) {
    case MarkerShape::disc:
      if (outlined) polygon(r + border, 32, 0.0, marker.outline);
      polygon(r, 32, 0.0, marker.color);
      break;
    case MarkerShape::square:
      if (outlined) polygon((r + border) * std::numbers::sqrt2, 4, std::numbers::pi / 4, marker.outline);
      polygon(r * std::numbers::sqrt2, 4, std::numbers::pi / 4, marker.color);
      break;
    case MarkerShape::diamond:
      if (outlined) polygon(r + border * std::numbers::sqrt2, 4, 0.0, marker.outline);
      polygon(r, 4, 0.0, marker.color);
      break;
    case MarkerShape::cross: {
      const double half_width = std::max(1.0, 0.18 * r);
      const Eigen::Vector2d d1 = Eigen::Vector2d(1.0, 1.0).normalized();
      const Eigen::Vector2d d2 = Eigen::Vector2d(1.0, -1.0).normalized();
      if (outlined) {
        bar(d1, r + border, half_width + border, marker.outline);
        bar(d2, r + border, half_width + border, marker.outline);
      }
      bar(d1, r, half_width, marker.color);
      bar(d2, r, half_width, marker.color);
      break;
    }
    case MarkerShape::ring:
      if (outlined) annulus(0.55 * r - border, r + border, marker.outline);
      annulus(0.55 * r, r, marker.color);
      break;
  }
}

// The corners are lifted like lines: near its tangent point the plane and the sphere would
// otherwise fight over the depth test.
void FlatBatch::add_plane_fill(const TangentPlane& plane, float lift) {
  const Eigen::Vector3f u = plane.basis.col(0) * plane.half_size;
  const Eigen::Vector3f v = plane.basis.col(1) * plane.half_size;
  const Eigen::Vector3f corners[4] = {plane.center - u - v, plane.center + u - v,
                                      plane.center + u + v, plane.center - u + v};
  FlatVertex q[4];
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d p = corners[k].cast<double>();
    p += static_cast<double>(lift) * (camera_.orthographic ? Eigen::Vector3d(-camera_.forward())
                                                           : Eigen::Vector3d((eye_ - p).normalized()));
    const Eigen::Vector4d clip = view_projection_ * p.homogeneous();
    q[k] = {clip.cast<float>(), plane.fill};
  }
  add_triangle(q[0], q[1], q[2]);
  add_triangle(q[0], q[2], q[3]);
}

void FlatBatch::add_frame(const Frame& frame, float lift) {
  for (int k = 0; k < 3; ++k) {
    Polyline axis;
    axis.points = {frame.origin, frame.origin + frame.axes.col(k)};
    axis.color = frame.colors[static_cast<std::size_t>(k)];
    axis.width = frame.width;
    add_polyline(axis, lift);
  }
}

void add_scene_lines(const Scene& scene, float lift, FlatBatch& opaque, FlatBatch& translucent) {
  for (const Polyline& line : scene.polylines) {
    (line.color.w() >= 1.0f ? opaque : translucent).add_polyline(line, lift);
  }
  for (const Marker& marker : scene.markers) {
    (marker.color.w() >= 1.0f ? opaque : translucent).add_marker(marker, lift);
  }
  for (const Frame& frame : scene.frames) opaque.add_frame(frame, lift);
  for (const TangentPlane& plane : scene.tangent_planes) {
    if (plane.border.w() > 0.0f && plane.border_width > 0.0f) {
      const Eigen::Vector3f u = plane.basis.col(0) * plane.half_size;
      const Eigen::Vector3f v = plane.basis.col(1) * plane.half_size;
      Polyline border;
      border.points = {plane.center - u - v, plane.center + u - v, plane.center + u + v,
                       plane.center - u + v};
      border.closed = true;
      border.color = plane.border;
      border.width = plane.border_width;
      (plane.border.w() >= 1.0f ? opaque : translucent).add_polyline(border, lift);
    }
  }
}

}  // namespace riemlab::render
