// Fitting a 3-D panel's drawing into the room its text leaves (docs/figures.md, "Style"): the
// free area of a panel lies between its top band (title, headings) and its bottom band (notes),
// inside the margins and left of a colour bar; the drawing (the sphere's outline, every curve,
// marker, plane, frame and ellipsoid) is zoomed (the field of view, or the orthographic height)
// and shifted (the camera's target, across the view) so that its box fills that area, centred.
// The scene file's camera keeps what it chose: the viewing direction and the distance (so the
// perspective). Panels framed together get one zoom, so that two spheres side by side are drawn
// the same size.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "scenes/figures/figure.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

// Between the panel's text bands, inside its margins, left of its colour bar (pixels of
// `viewport`, a panel at the design height).
Eigen::AlignedBox2f free_area(const render::Scene& panel, const render::Viewport& viewport);

// The box, in pixels of `viewport`, of everything the panel draws in 3-D (widths and marker sizes
// included), or nothing if it draws nothing, if a point is behind the eye or the eye inside the
// sphere.
std::optional<Eigen::AlignedBox2f> drawing_box(const render::Scene& panel, const render::Viewport& viewport);

// Frames the panels `which` of the figure (each at its design size) into their free areas, all
// with the zoom of the one that needs the least, each centred in its own area; with `same_area`,
// the areas' vertical extents are made one (their common part), so that the drawings line up.
// Panels that cannot be framed (the eye inside the sphere or a point behind the eye: a scene
// file's odd camera) keep their cameras as the scene file gave them, as does a fit that would
// leave the renderer's limits.
void frame_panels(Figure& figure, const std::vector<int>& which, bool same_area = true);

}  // namespace riemlab::figures
