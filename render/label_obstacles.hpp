// What an automatically placed label must keep clear of (label_layout.hpp), and what the tests
// check the layout against: the visible markers, the visible ink of the lines, the opaque
// sphere's outline and the colour bar, all in the viewport's pixels.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::render {

// Whether a world point is seen: not behind the eye, and not hidden by the scene's opaque sphere.
bool point_visible(const Scene& scene, const Camera& camera, const Eigen::Vector3d& point);
bool point_visible(const Scene& scene, const CameraView& view, const Eigen::Vector3d& point);

struct MarkerDisc {
  Eigen::Vector2f centre;
  float radius = 0.0f;
};
// The visible markers as discs in pixels.
std::vector<MarkerDisc> visible_markers(const Scene& scene, const Camera& camera,
                                        const Viewport& viewport);

struct InkSegment {
  Eigen::Vector2f a, b;
  float width = 0.0f;  // pixels
};
// The visible parts of the scene's polylines, frame axes and tangent planes' outlines, as pixel
// segments about `max_length` pixels long or shorter (a line going behind the sphere is cut there).
std::vector<InkSegment> visible_segments(const Scene& scene, const Camera& camera,
                                         const Viewport& viewport, float max_length = 3.0f);

// The outline of the scene's opaque sphere (none if it is hidden, translucent or around the eye),
// as pixel segments: the layout keeps labels off it as off a line.
std::vector<InkSegment> sphere_outline(const Scene& scene, const Camera& camera, const Viewport& viewport);

// The box the overlay's colour bar (ticks and title included) occupies, if the scene has one.
std::optional<Eigen::AlignedBox2f> colorbar_box(const Scene& scene, const Viewport& viewport);

}  // namespace riemlab::render
