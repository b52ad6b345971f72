// The fields of every struct of a render::Scene (scene.hpp), listed once with what values each may
// hold: for_each_field(x, f) calls f(name, field, bound) for each field of x in declaration order.
// What walks a whole scene uses it: the explorer's change detection (app/gui/scene_fingerprint.cpp)
// and the check that a scene is within its limits (scenes/scene_limits.cpp), and the reading of a
// scene file's charts (scenes/field_reader.hpp), so that a field added to a struct is hashed and
// checked (and a chart's read) once it is listed here; tests/render/test_scene_fields.cpp
// fails until it is (it counts each struct's fields as an aggregate and compares with this list).
#pragma once

#include <array>
#include <limits>
#include <type_traits>
#include <vector>

#include "render/scene.hpp"

namespace riemlab::render {

// What a field may hold beyond what its type says (every colour's channels lie in [0, 1] and every
// text has at most kMaxTextBytes, whatever its bound): a number, or each number of a vector,
// matrix or list, within [low, high] (within), in (0, high] (positive_at_most) or within +-high
// (magnitude); a list at most max_count long. Conditions between fields (a width whose unit is
// another field, a range's two ends) are checked by scenes/scene_limits.cpp.
struct FieldBound {
  enum class Kind { none, within, positive_at_most, magnitude };
  Kind kind = Kind::none;
  double low = 0.0, high = 0.0;
  long long max_count = std::numeric_limits<long long>::max();
};

inline constexpr FieldBound kFree{};
constexpr FieldBound within(double low, double high) { return {FieldBound::Kind::within, low, high}; }
constexpr FieldBound positive_at_most(double high) {
  return {FieldBound::Kind::positive_at_most, 0.0, high};
}
constexpr FieldBound magnitude(double high) { return {FieldBound::Kind::magnitude, -high, high}; }
constexpr FieldBound at_most(long long count, FieldBound each = kFree) {
  each.max_count = count;
  return each;
}
// A point of the scene, a pixel position, a unit-length column (of a rotation or a basis).
inline constexpr FieldBound kWorld = magnitude(kMaxWorldCoordinate);
inline constexpr FieldBound kPixel = magnitude(kMaxPixelCoordinate);
inline constexpr FieldBound kUnitEntries = magnitude(1.0 + 1e-3);
inline constexpr FieldBound kPixelSize = positive_at_most(kMaxPixelSize);
inline constexpr FieldBound kFontSize = positive_at_most(kMaxFontSize);
inline constexpr FieldBound kChartValue = magnitude(kMaxRangeMagnitude);

// For the walkers of the list: whether a field is a list of values (std::vector, std::array).
template <class T>
struct IsFieldList : std::false_type {};
template <class T>
struct IsFieldList<std::vector<T>> : std::true_type {};
template <class T, std::size_t N>
struct IsFieldList<std::array<T, N>> : std::true_type {};

template <class F>
void for_each_field(const Camera& x, F&& f) {
  f("azimuth_deg", x.azimuth_deg, within(-360.0, 360.0));
  f("elevation_deg", x.elevation_deg, within(-90.0, 90.0));
  f("distance", x.distance, within(kMinCameraDistance, kMaxCameraDistance));
  f("target", x.target, kWorld);
  f("fov_deg", x.fov_deg, within(kMinFovDeg, kMaxFovDeg));
  f("orthographic", x.orthographic, kFree);
  f("ortho_height", x.ortho_height, within(kMinOrthoHeight, kMaxOrthoHeight));
}

template <class F>
void for_each_field(const FieldTerm& x, F&& f) {
  f("rotation", x.rotation, kUnitEntries);
  f("precision", x.precision, magnitude(kMaxFieldMagnitude));
  f("constant", x.constant, magnitude(kMaxFieldMagnitude));
}

template <class F>
void for_each_field(const SphereField& x, F&& f) {
  f("combine", x.combine, kFree);
  f("terms", x.terms, at_most(kMaxFieldTerms));
}

template <class F>
void for_each_field(const Heatmap& x, F&& f) {
  f("field", x.field, kFree);
  f("colormap", x.colormap, kFree);
  f("low", x.low, kFree);
  f("high", x.high, kFree);
  f("colorbar", x.colorbar, kFree);
  f("colorbar_label", x.colorbar_label, kFree);
  f("contour_levels", x.contour_levels, kFree);
  f("contour_color", x.contour_color, kFree);
  f("contour_width", x.contour_width, within(0.0, kMaxPixelSize));
}

template <class F>
void for_each_field(const SphereSurface& x, F&& f) {
  f("visible", x.visible, kFree);
  f("color", x.color, kFree);
  f("heatmap", x.heatmap, kFree);
}

template <class F>
void for_each_field(const Polyline& x, F&& f) {
  f("points", x.points, kWorld);
  f("color", x.color, kFree);
  f("width", x.width, kFree);
  f("width_unit", x.width_unit, kFree);
  f("closed", x.closed, kFree);
  f("dashed", x.dashed, kFree);
  f("dash_length", x.dash_length, kFree);
  f("gap_length", x.gap_length, kFree);
}

template <class F>
void for_each_field(const Marker& x, F&& f) {
  f("position", x.position, kWorld);
  f("color", x.color, kFree);
  f("size", x.size, kPixelSize);
  f("shape", x.shape, kFree);
  f("outline", x.outline, kFree);
}

template <class F>
void for_each_field(const TangentPlane& x, F&& f) {
  f("center", x.center, kWorld);
  f("basis", x.basis, kUnitEntries);
  f("half_size", x.half_size, positive_at_most(kMaxWorldCoordinate));
  f("fill", x.fill, kFree);
  f("border", x.border, kFree);
  f("border_width", x.border_width, within(0.0, kMaxPixelSize));
}

template <class F>
void for_each_field(const Frame& x, F&& f) {
  f("origin", x.origin, kWorld);
  f("axes", x.axes, kWorld);
  f("width", x.width, kPixelSize);
  f("colors", x.colors, kFree);
}

template <class F>
void for_each_field(const Ellipsoid& x, F&& f) {
  f("center", x.center, kWorld);
  f("transform", x.transform, kWorld);
  f("color", x.color, kFree);
}

template <class F>
void for_each_field(const Label& x, F&& f) {
  f("text", x.text, kFree);
  f("anchor_world", x.anchor_world, kWorld);
  f("pixel", x.pixel, kPixel);
  f("offset", x.offset, kPixel);
  f("color", x.color, kFree);
  f("size", x.size, kFontSize);
  f("hide_behind_sphere", x.hide_behind_sphere, kFree);
  f("placement", x.placement, kFree);
  f("halo", x.halo, kFree);
}

template <class F>
void for_each_field(const ChartLine& x, F&& f) {
  f("points", x.points, kChartValue);
  f("color", x.color, kFree);
  f("width", x.width, kPixelSize);
}

template <class F>
void for_each_field(const ChartBox& x, F&& f) {
  f("x", x.x, kChartValue);
  f("half_width", x.half_width, kChartValue);
  f("whisker_low", x.whisker_low, kChartValue);
  f("q1", x.q1, kChartValue);
  f("median", x.median, kChartValue);
  f("q3", x.q3, kChartValue);
  f("whisker_high", x.whisker_high, kChartValue);
  f("outliers", x.outliers, kChartValue);
  f("fill", x.fill, kFree);
  f("stroke", x.stroke, kFree);
}

template <class F>
void for_each_field(const ChartMatrix& x, F&& f) {
  f("rows", x.rows, within(0, kMaxMatrixSide));
  f("cols", x.cols, within(0, kMaxMatrixSide));
  f("values", x.values, kChartValue);
  f("colormap", x.colormap, kFree);
  f("low", x.low, kFree);
  f("high", x.high, kFree);
  f("row_labels", x.row_labels, at_most(kMaxMatrixSide));
  f("col_labels", x.col_labels, at_most(kMaxMatrixSide));
  f("show_values", x.show_values, kFree);
  f("value_decimals", x.value_decimals, within(-1, kMaxValueDecimals));
}

template <class F>
void for_each_field(const Chart& x, F&& f) {
  f("origin", x.origin, kPixel);
  f("size", x.size, kPixel);
  f("title", x.title, kFree);
  f("x_label", x.x_label, kFree);
  f("y_label", x.y_label, kFree);
  f("x_range", x.x_range, kFree);
  f("y_range", x.y_range, kFree);
  f("x_ticks", x.x_ticks, within(0, kMaxChartTicks));
  f("y_ticks", x.y_ticks, within(0, kMaxChartTicks));
  f("x_tick_labels", x.x_tick_labels, at_most(kMaxChartCategories));
  f("x_grid", x.x_grid, kFree);
  f("x_axis_ticks", x.x_axis_ticks, kFree);
  f("lines", x.lines, kFree);
  f("boxes", x.boxes, at_most(kMaxChartBoxes));
  f("matrix", x.matrix, kFree);
  f("background", x.background, kFree);
  f("axis_color", x.axis_color, kFree);
  f("font_size", x.font_size, kFontSize);
}

template <class F>
void for_each_field(const Scene& x, F&& f) {
  f("background", x.background, kFree);
  f("camera", x.camera, kFree);
  f("sphere", x.sphere, kFree);
  f("polylines", x.polylines, at_most(kMaxPolylines));
  f("markers", x.markers, at_most(kMaxMarkers));
  f("tangent_planes", x.tangent_planes, at_most(kMaxTangentPlanes));
  f("frames", x.frames, at_most(kMaxFrames));
  f("ellipsoids", x.ellipsoids, at_most(kMaxEllipsoids));
  f("labels", x.labels, at_most(kMaxLabels));
  f("charts", x.charts, at_most(kMaxCharts));
}

}  // namespace riemlab::render
