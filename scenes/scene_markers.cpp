// A scene file's markers (docs/scene-format.md): points drawn as discs, squares, diamonds, crosses
// or rings, with their labels; coordinate frames (a rotation matrix or a unit quaternion, axes of
// a given length); and labels anchored at a point of the scene or at a pixel.
#include <Eigen/Geometry>

#include <cmath>

#include "scenes/scene_builder.hpp"

namespace riemlab::scenes::detail {

void SceneBuilder::point(const json::Value& p) {
  check_members(p, {"position", "color", "size", "shape", "outline", "label"});
  render::Marker m;
  m.position = any_point(p["position"]).cast<float>();
  if (const auto* c = p.find("color")) m.color = read_color(*c);
  if (const auto* s = p.find("size")) {
    m.size = static_cast<float>(read_positive_at_most(*s, render::kMaxPixelSize));
  }
  if (const auto* s = p.find("shape")) {
    m.shape = static_cast<render::MarkerShape>(
        read_choice(*s, {"disc", "square", "diamond", "cross", "ring"}));
  }
  if (const auto* o = p.find("outline")) m.outline = read_color(*o);
  scene().markers.push_back(m);
  if (const auto* l = p.find("label")) {
    render::Label label;
    label.text = read_text(*l);
    label.anchor_world = m.position;
    label.color = m.color;
    label.color[3] = 1.0f;
    scene().labels.push_back(label);
  }
}

void SceneBuilder::frame(const json::Value& f) {
  check_members(f, {"origin", "rotation", "quaternion", "length", "width"});
  render::Frame out;
  out.origin = read_position(f["origin"]).cast<float>();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (f.contains("rotation") && f.contains("quaternion")) {
    fail(f, "give either rotation or quaternion, not both");
  }
  if (const auto* m = f.find("rotation")) {
    r = read_square<3>(*m);
    if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 && r.determinant() > 0)) {
      fail(*m, "expected a rotation matrix (orthonormal, determinant 1)");
    }
  }
  if (const auto* q = f.find("quaternion")) {
    const auto w = q->numbers(4);  // (w, x, y, z), w first (docs/conventions.md)
    const Eigen::Quaterniond quat(w[0], w[1], w[2], w[3]);
    if (!(std::abs(quat.norm() - 1.0) < 1e-6)) fail(*q, "expected a unit quaternion [w, x, y, z]");
    r = quat.normalized().toRotationMatrix();
  }
  const double length =
      f.contains("length") ? read_positive_at_most(f["length"], render::kMaxWorldCoordinate) : 0.3;
  out.axes = (r * length).cast<float>();
  if (const auto* w = f.find("width")) {
    out.width = static_cast<float>(read_positive_at_most(*w, render::kMaxPixelSize));
  }
  scene().frames.push_back(out);
}

void SceneBuilder::label(const json::Value& l) {
  check_members(l, {"text", "at", "pixel", "color", "size", "offset"});
  render::Label out;
  out.text = read_text(l["text"]);
  if (l.contains("at") == l.contains("pixel")) fail(l, "give exactly one of at and pixel");
  if (const auto* a = l.find("at")) out.anchor_world = any_point(*a).cast<float>();
  if (const auto* p = l.find("pixel")) out.pixel = read_pixel(*p).cast<float>();
  if (const auto* c = l.find("color")) out.color = read_color(*c);
  if (const auto* s = l.find("size")) {
    out.size = static_cast<float>(read_positive_at_most(*s, render::kMaxFontSize));
  }
  if (const auto* o = l.find("offset")) out.offset = read_pixel(*o).cast<float>();
  scene().labels.push_back(out);
}

}  // namespace riemlab::scenes::detail
