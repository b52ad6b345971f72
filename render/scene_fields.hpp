// The fields of every struct of a render::Scene (scene.hpp), listed once: for_each_field(x, f)
// calls f(name, field) for each field of x in declaration order. What walks a whole scene (the
// explorer's change detection, app/gui/scene_fingerprint.cpp) uses it, so that a field added to
// a struct is seen once it is listed here; tests/render/test_scene_fields.cpp fails until it is
// (it counts each struct's fields as an aggregate and compares with this list).
#pragma once

#include "render/scene.hpp"

namespace riemlab::render {

template <class F>
void for_each_field(const Camera& x, F&& f) {
  f("azimuth_deg", x.azimuth_deg);
  f("elevation_deg", x.elevation_deg);
  f("distance", x.distance);
  f("target", x.target);
  f("fov_deg", x.fov_deg);
  f("orthographic", x.orthographic);
  f("ortho_height", x.ortho_height);
}

template <class F>
void for_each_field(const FieldTerm& x, F&& f) {
  f("rotation", x.rotation);
  f("precision", x.precision);
  f("constant", x.constant);
}

template <class F>
void for_each_field(const SphereField& x, F&& f) {
  f("combine", x.combine);
  f("terms", x.terms);
}

template <class F>
void for_each_field(const Heatmap& x, F&& f) {
  f("field", x.field);
  f("colormap", x.colormap);
  f("low", x.low);
  f("high", x.high);
  f("colorbar", x.colorbar);
  f("colorbar_label", x.colorbar_label);
  f("contour_levels", x.contour_levels);
  f("contour_color", x.contour_color);
  f("contour_width", x.contour_width);
}

template <class F>
void for_each_field(const SphereSurface& x, F&& f) {
  f("visible", x.visible);
  f("color", x.color);
  f("heatmap", x.heatmap);
}

template <class F>
void for_each_field(const Polyline& x, F&& f) {
  f("points", x.points);
  f("color", x.color);
  f("width", x.width);
  f("width_unit", x.width_unit);
  f("closed", x.closed);
  f("dashed", x.dashed);
  f("dash_length", x.dash_length);
  f("gap_length", x.gap_length);
}

template <class F>
void for_each_field(const Marker& x, F&& f) {
  f("position", x.position);
  f("color", x.color);
  f("size", x.size);
  f("shape", x.shape);
  f("outline", x.outline);
}

template <class F>
void for_each_field(const TangentPlane& x, F&& f) {
  f("center", x.center);
  f("basis", x.basis);
  f("half_size", x.half_size);
  f("fill", x.fill);
  f("border", x.border);
  f("border_width", x.border_width);
}

template <class F>
void for_each_field(const Frame& x, F&& f) {
  f("origin", x.origin);
  f("axes", x.axes);
  f("width", x.width);
  f("colors", x.colors);
}

template <class F>
void for_each_field(const Ellipsoid& x, F&& f) {
  f("center", x.center);
  f("transform", x.transform);
  f("color", x.color);
}

template <class F>
void for_each_field(const Label& x, F&& f) {
  f("text", x.text);
  f("anchor_world", x.anchor_world);
  f("pixel", x.pixel);
  f("offset", x.offset);
  f("color", x.color);
  f("size", x.size);
  f("hide_behind_sphere", x.hide_behind_sphere);
  f("placement", x.placement);
  f("halo", x.halo);
}

template <class F>
void for_each_field(const ChartLine& x, F&& f) {
  f("points", x.points);
  f("color", x.color);
  f("width", x.width);
}

template <class F>
void for_each_field(const ChartBox& x, F&& f) {
  f("x", x.x);
  f("half_width", x.half_width);
  f("whisker_low", x.whisker_low);
  f("q1", x.q1);
  f("median", x.median);
  f("q3", x.q3);
  f("whisker_high", x.whisker_high);
  f("outliers", x.outliers);
  f("fill", x.fill);
  f("stroke", x.stroke);
}

template <class F>
void for_each_field(const ChartMatrix& x, F&& f) {
  f("rows", x.rows);
  f("cols", x.cols);
  f("values", x.values);
  f("colormap", x.colormap);
  f("low", x.low);
  f("high", x.high);
  f("row_labels", x.row_labels);
  f("col_labels", x.col_labels);
  f("show_values", x.show_values);
}

template <class F>
void for_each_field(const Chart& x, F&& f) {
  f("origin", x.origin);
  f("size", x.size);
  f("title", x.title);
  f("x_label", x.x_label);
  f("y_label", x.y_label);
  f("x_range", x.x_range);
  f("y_range", x.y_range);
  f("x_ticks", x.x_ticks);
  f("y_ticks", x.y_ticks);
  f("x_tick_labels", x.x_tick_labels);
  f("lines", x.lines);
  f("boxes", x.boxes);
  f("matrix", x.matrix);
  f("background", x.background);
  f("axis_color", x.axis_color);
  f("font_size", x.font_size);
}

template <class F>
void for_each_field(const Scene& x, F&& f) {
  f("background", x.background);
  f("camera", x.camera);
  f("sphere", x.sphere);
  f("polylines", x.polylines);
  f("markers", x.markers);
  f("tangent_planes", x.tangent_planes);
  f("frames", x.frames);
  f("ellipsoids", x.ellipsoids);
  f("labels", x.labels);
  f("charts", x.charts);
}

}  // namespace riemlab::render
