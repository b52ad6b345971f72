#include "render/label_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace riemlab::render {
namespace {

using Box = Eigen::AlignedBox2f;
using Vec2 = Eigen::Vector2f;

// The candidates: 16 directions (the first towards the upper right; y grows downwards) at these
// distances beyond the anchor's marker, in units of the label's size.
constexpr int kDirections = 16;
constexpr float kRings[] = {0.15f, 0.45f, 0.9f, 1.5f, 2.3f, 3.3f, 4.5f, 6.0f};
constexpr int kRingsWithoutLeader = 2;
constexpr float kPadding = 0.15f;  // margin kept around a label's box, of its size

// Costs, per unit of covered area in units of the label's size squared.
constexpr float kLabelWeight = 40.0f;
constexpr float kMarkerWeight = 20.0f;
constexpr float kInkWeight = 8.0f;
constexpr float kColorbarWeight = 20.0f;
constexpr float kRingPenalty = 0.06f;       // per ring further out
constexpr float kDirectionPenalty = 0.02f;  // at the direction opposite the preferred one

Box box_of(const Vec2& origin, const TextLayout& t) {
  return Box(Vec2(origin.x(), origin.y() + t.top), Vec2(origin.x() + t.width, origin.y() + t.bottom));
}

Box padded(const Box& b, float pad) {
  return Box(b.min() - Vec2::Constant(pad), b.max() + Vec2::Constant(pad));
}

// Ink of the lines, as short pieces bucketed on a grid for box queries.
class InkGrid {
 public:
  InkGrid(const std::vector<InkSegment>& segments, const Viewport& viewport)
      : cell_(std::max(4.0f, static_cast<float>(viewport.height) / 32.0f)),
        cols_(static_cast<int>(std::ceil(viewport.width / cell_)) + 1),
        rows_(static_cast<int>(std::ceil(viewport.height / cell_)) + 1),
        cells_(static_cast<std::size_t>(cols_) * rows_) {
    for (const InkSegment& s : segments) add(s);
  }
  void add(const InkSegment& s) {
    Piece p{0.5f * (s.a + s.b), s.width, s.width * std::max((s.b - s.a).norm(), 0.5f)};
    max_width_ = std::max(max_width_, s.width);
    const int cx = std::clamp(static_cast<int>(p.at.x() / cell_), 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(p.at.y() / cell_), 0, rows_ - 1);
    cells_[static_cast<std::size_t>(cy) * cols_ + cx].push_back(p);
  }
  // The ink area within `pad` of the box (each piece counted where its width reaches).
  float covered(const Box& box, float pad) const {
    const float reach = pad + 0.5f * max_width_ + cell_;
    const int x0 = std::clamp(static_cast<int>((box.min().x() - reach) / cell_), 0, cols_ - 1);
    const int x1 = std::clamp(static_cast<int>((box.max().x() + reach) / cell_), 0, cols_ - 1);
    const int y0 = std::clamp(static_cast<int>((box.min().y() - reach) / cell_), 0, rows_ - 1);
    const int y1 = std::clamp(static_cast<int>((box.max().y() + reach) / cell_), 0, rows_ - 1);
    float sum = 0.0f;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (const Piece& p : cells_[static_cast<std::size_t>(y) * cols_ + x]) {
          const float r = pad + 0.5f * p.width;
          if (p.at.x() >= box.min().x() - r && p.at.x() <= box.max().x() + r && p.at.y() >= box.min().y() - r &&
              p.at.y() <= box.max().y() + r)
            sum += p.area;
        }
    return sum;
  }

 private:
  struct Piece {
    Vec2 at;
    float width;
    float area;
  };
  float cell_;
  int cols_, rows_;
  std::vector<std::vector<Piece>> cells_;
  float max_width_ = 0.0f;
};

}  // namespace

float overlap_area(const Box& a, const Box& b) {
  const float w = std::min(a.max().x(), b.max().x()) - std::max(a.min().x(), b.min().x());
  const float h = std::min(a.max().y(), b.max().y()) - std::max(a.min().y(), b.min().y());
  return w > 0.0f && h > 0.0f ? w * h : 0.0f;
}

bool box_meets_disc(const Box& box, const Vec2& c, float r) {
  const Vec2 nearest = c.cwiseMax(box.min()).cwiseMin(box.max());
  return (nearest - c).squaredNorm() < r * r;
}

float distance_box_to_segment(const Box& box, const Vec2& a, const Vec2& b) {
  // Liang-Barsky: does the segment enter the box?
  float t0 = 0.0f, t1 = 1.0f;
  const Vec2 d = b - a;
  bool inside = true;
  for (int k = 0; k < 2 && inside; ++k) {
    const float p[2] = {-d[k], d[k]};
    const float q[2] = {a[k] - box.min()[k], box.max()[k] - a[k]};
    for (int j = 0; j < 2; ++j) {
      if (p[j] == 0.0f) {
        if (q[j] < 0.0f) inside = false;
      } else {
        const float t = q[j] / p[j];
        if (p[j] < 0.0f) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
      }
    }
  }
  if (inside && t0 <= t1) return 0.0f;
  const auto point_to_box = [&](const Vec2& p) { return (p.cwiseMax(box.min()).cwiseMin(box.max()) - p).norm(); };
  const auto point_to_segment = [&](const Vec2& p) {
    const float len2 = d.squaredNorm();
    const float t = len2 > 0.0f ? std::clamp((p - a).dot(d) / len2, 0.0f, 1.0f) : 0.0f;
    return (a + t * d - p).norm();
  };
  float best = std::min(point_to_box(a), point_to_box(b));
  for (const Vec2& corner : {box.min(), box.max(), Vec2(box.min().x(), box.max().y()), Vec2(box.max().x(), box.min().y())})
    best = std::min(best, point_to_segment(corner));
  return best;
}

namespace {

// Each label's anchor in pixels, its placed text at its fixed position, and whether it is placed
// automatically; labels whose anchor is hidden are not shown.
struct Anchored {
  std::vector<PlacedLabel> placed;
  std::vector<Vec2> anchors;
  std::vector<bool> automatic;
};

Anchored anchor_labels(const Scene& scene, const Camera& camera, const Viewport& viewport,
                       const TextMetrics& metrics) {
  const std::size_t count = scene.labels.size();
  Anchored a{std::vector<PlacedLabel>(count), std::vector<Vec2>(count, Vec2::Zero()),
             std::vector<bool>(count, false)};
  for (std::size_t i = 0; i < count; ++i) {
    const Label& l = scene.labels[i];
    PlacedLabel& p = a.placed[i];
    p.text = layout_text(l.text, l.size, metrics);
    Vec2 anchor = l.pixel;
    if (l.anchor_world) {
      const Eigen::Vector3d world = l.anchor_world->cast<double>();
      const auto pixel = camera.project(world, viewport);
      if (!pixel) continue;
      const bool opaque_sphere = scene.sphere.visible && scene.sphere.color.w() >= 0.99f;
      if (l.hide_behind_sphere && opaque_sphere && !point_visible(scene, camera, world)) continue;
      anchor = pixel->cast<float>();
    }
    p.shown = true;
    a.anchors[i] = anchor;
    a.automatic[i] = l.anchor_world.has_value() && l.placement == LabelPlacement::automatic;
    p.origin = anchor + l.offset - Vec2(0.0f, l.size);  // offset: the main line's bottom-left corner
    p.box = box_of(p.origin, p.text);
  }
  return a;
}

// What an automatic label must keep clear of, and the search for its place: rings of candidate
// positions around the anchor, each scored by its overlap with the other labels, the markers,
// the ink of the lines, the leaders placed so far and the colour bar, and by how far and how
// turned it is; a place inside the picture beats any outside it.
class LabelPlacer {
 public:
  LabelPlacer(const Scene& scene, const Camera& camera, const Viewport& viewport, Anchored& a)
      : scene_(scene),
        a_(a),
        markers_(visible_markers(scene, camera, viewport)),
        ink_(visible_segments(scene, camera, viewport, std::max(0.5f, static_cast<float>(viewport.height) / 400.0f)),
             viewport),
        colorbar_(colorbar_box(scene, viewport)),
        leaders_(scene.labels.size()) {
    // The opaque sphere's outline: a label is inside it or outside it, not across it.
    for (const InkSegment& s : sphere_outline(scene, camera, viewport)) ink_.add(s);
    // Inside the picture, a little away from its edges (8 pixels at 1024 high).
    const float edge = std::max(2.0f, static_cast<float>(viewport.height) / 128.0f);
    frame_ = Box(Vec2::Constant(edge), Vec2(viewport.width - edge, viewport.height - edge));
  }

  void place(std::size_t i, bool final_pass) {
    const Label& l = scene_.labels[i];
    PlacedLabel& p = a_.placed[i];
    const float size = std::max(l.size, 1.0f);
    // The anchor's own marker: start beyond it.
    float r0 = 0.0f;
    for (const MarkerDisc& m : markers_)
      if ((m.centre - a_.anchors[i]).norm() < 1.5f) r0 = std::max(r0, m.radius);
    Candidate best;
    best.origin = p.origin;
    for (int ring = 0; ring < static_cast<int>(std::size(kRings)); ++ring) {
      const float d = r0 + kRings[ring] * size;
      for (int k = 0; k < kDirections; ++k) {
        const float angle = -0.25f * std::numbers::pi_v<float> + 2.0f * std::numbers::pi_v<float> * k / kDirections;
        const Vec2 u(std::cos(angle), std::sin(angle));
        const float stretch = 1.0f / std::max(std::abs(u.x()), std::abs(u.y()));
        const Vec2 half(0.5f * p.text.width, 0.5f * (p.text.bottom - p.text.top));
        const Vec2 centre = a_.anchors[i] + d * u + stretch * u.cwiseProduct(half);
        const Vec2 origin = centre - Vec2(half.x(), p.text.top + half.y());
        const Box box = box_of(origin, p.text);
        const bool inside = frame_.contains(box);
        const float cost = score(i, box, size, ring, angle, inside, final_pass);
        if ((inside && !best.inside) || (inside == best.inside && cost < best.cost))
          best = {cost, origin, ring, inside};
      }
    }
    p.origin = best.origin;
    p.box = box_of(best.origin, p.text);
    p.leader.reset();
    leaders_[i].reset();
    if (best.ring >= kRingsWithoutLeader) add_leader(i, p, r0, size);
  }

 private:
  struct Candidate {
    float cost = std::numeric_limits<float>::infinity();
    Vec2 origin = Vec2::Zero();
    int ring = 0;
    bool inside = false;
  };

  float score(std::size_t i, const Box& box, float size, int ring, float angle, bool inside, bool final_pass) const {
    const std::size_t count = scene_.labels.size();
    const float pad = kPadding * size, unit = size * size;
    const Box wide = padded(box, pad);
    float cost = 0.0f;
    for (std::size_t j = 0; j < count; ++j) {
      if (j == i || !a_.placed[j].shown || (a_.automatic[j] && !final_pass && j > i)) continue;
      cost += kLabelWeight * overlap_area(wide, a_.placed[j].box) / unit;
    }
    for (const MarkerDisc& m : markers_) {
      const Box square(m.centre - Vec2::Constant(m.radius), m.centre + Vec2::Constant(m.radius));
      cost += kMarkerWeight * overlap_area(wide, square) / unit;
    }
    cost += kInkWeight * ink_.covered(box, pad) / unit;
    for (std::size_t j = 0; j < count; ++j)
      if (j != i && leaders_[j] && distance_box_to_segment(wide, leaders_[j]->a, leaders_[j]->b) < 1.0f)
        cost += kInkWeight * 0.5f;
    if (colorbar_) cost += kColorbarWeight * overlap_area(wide, *colorbar_) / unit;
    cost += kRingPenalty * ring;
    const float turn = std::abs(std::remainder(angle + 0.25f * std::numbers::pi_v<float>, 2.0f * std::numbers::pi_v<float>));
    cost += kDirectionPenalty * turn / std::numbers::pi_v<float>;
    if (!inside) cost += box.volume() - overlap_area(box, frame_);  // compared among outside ones
    return cost;
  }

  // A leader from beyond the anchor's marker to just short of the label's nearest point.
  void add_leader(std::size_t i, PlacedLabel& p, float r0, float size) {
    const Vec2 nearest = a_.anchors[i].cwiseMax(p.box.min()).cwiseMin(p.box.max());
    const Vec2 along = nearest - a_.anchors[i];
    const float gap = kLeaderGap * size;
    if (along.norm() > r0 + gap + 2.0f) {
      const Vec2 from = a_.anchors[i] + along.normalized() * (r0 + 1.0f);
      const Vec2 to = nearest - along.normalized() * gap;
      p.leader = std::make_pair(from, to);
      leaders_[i] = InkSegment{from, to, 1.0f};
    }
  }

  const Scene& scene_;
  Anchored& a_;
  std::vector<MarkerDisc> markers_;
  InkGrid ink_;
  std::optional<Box> colorbar_;
  Box frame_;
  std::vector<std::optional<InkSegment>> leaders_;  // of the labels placed so far: obstacles
};

}  // namespace

std::vector<PlacedLabel> layout_labels(const Scene& scene, const Camera& camera, const Viewport& viewport,
                                       const TextMetrics& metrics) {
  Anchored a = anchor_labels(scene, camera, viewport, metrics);
  const std::size_t count = scene.labels.size();
  bool any_automatic = false;
  for (std::size_t i = 0; i < count; ++i) any_automatic = any_automatic || (a.placed[i].shown && a.automatic[i]);
  if (!any_automatic) return a.placed;
  LabelPlacer placer(scene, camera, viewport, a);
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < count; ++i)
      if (a.placed[i].shown && a.automatic[i]) placer.place(i, pass == 1);
  return a.placed;
}

}  // namespace riemlab::render
