// Where a scene's labels go: every label's text box in pixels, for the overlay to draw and for
// tests to check. A fixed label is where its anchor and offset put it. An automatic one
// (LabelPlacement::automatic) is tried at 16 directions and 8 distances around its projected
// anchor, and goes where its box (with a margin) covers the least of: the other labels' boxes,
// the visible markers' discs, the visible lines' ink (polylines, frame axes and the outlines of
// tangent planes, by width), the opaque sphere's outline, the heatmap's colour bar; inside the viewport; nearer and to the
// upper right being preferred. A label placed beyond the first two rings of distances gets a thin
// leader line from its anchor, which stops kLeaderGap of its size short of its box. Labels
// are placed in the scene's order, twice (the second pass moves each with all others known).
// Everything is in the viewport's pixels, so the layout scales with the picture: the same scene
// fitted to another size (figure_renderer.hpp) lays out the same way.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/camera.hpp"
#include "render/label_obstacles.hpp"
#include "render/scene.hpp"
#include "render/text_metrics.hpp"

namespace riemlab::render {

// The gap between a leader's end and its label's box, of the label's size.
inline constexpr float kLeaderGap = 0.3f;

struct PlacedLabel {
  bool shown = false;          // false: behind the sphere, or its anchor behind the eye
  Eigen::Vector2f origin = Eigen::Vector2f::Zero();  // top-left corner of the text's main line
  Eigen::AlignedBox2f box;     // the whole text (scripts included), pixels
  TextLayout text;             // the runs, relative to origin
  std::optional<std::pair<Eigen::Vector2f, Eigen::Vector2f>> leader;  // from the anchor to the box
};

// One per scene label, in order.
std::vector<PlacedLabel> layout_labels(const Scene& scene, const Camera& camera,
                                       const Viewport& viewport,
                                       const TextMetrics& metrics = TextMetrics::overlay());

// Geometry used by the layout and its tests.
float overlap_area(const Eigen::AlignedBox2f& a, const Eigen::AlignedBox2f& b);
bool box_meets_disc(const Eigen::AlignedBox2f& box, const Eigen::Vector2f& centre, float radius);
float distance_box_to_segment(const Eigen::AlignedBox2f& box, const Eigen::Vector2f& a,
                              const Eigen::Vector2f& b);

}  // namespace riemlab::render
