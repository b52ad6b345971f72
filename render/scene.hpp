// A scene is plain data: what to draw, with which colour and size. It is built from engine
// results (scenes/ builds one from a scene file) and drawn by a Renderer into whatever
// framebuffer is bound. Nothing here knows of GL, of the engine or of files.
//
// Colours are RGBA in [0, 1]; alpha < 1 makes a primitive translucent. Positions are world
// coordinates (the unit sphere S^2 is centred at the origin). Sizes in pixels are at the
// framebuffer's resolution.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/camera.hpp"
#include "render/colormap.hpp"

namespace riemlab::render {

// ---- limits ----
// What a scene may hold, so that any scene is drawn in bounded time and memory, and every number
// is representable in the float precision it is drawn in (GL vertices, uniforms, Dear ImGui's
// draw lists). docs/scene-format.md, "Limits", lists each with its value and why; readers of
// scene files and figure configurations refuse what exceeds them with an error naming the field
// and the limit (scenes/scene_limits.hpp), and the drawing code stays bounded for any scene.

// Images: memory (4x multisampled colour and depth) and time grow with the pixel count.
inline constexpr int kMaxImageSide = 8192;
inline constexpr long long kMaxImagePixels = 4096LL * 4096LL;
// Positions in world units (the unit sphere is at the origin); also the camera's target.
inline constexpr double kMaxWorldCoordinate = 1e3;
// The camera: beyond these the view matrices lose every digit of float precision.
inline constexpr double kMinCameraDistance = 1e-3, kMaxCameraDistance = 1e4;
inline constexpr double kMinFovDeg = 0.01, kMaxFovDeg = 179.0;
inline constexpr double kMinOrthoHeight = 1e-3, kMaxOrthoHeight = 1e4;
// Sizes in pixels (line widths, marker diameters, outline widths) and font heights.
inline constexpr double kMaxPixelSize = 1024.0;
inline constexpr double kMaxFontSize = 512.0;
// Pixel positions and extents (labels, offsets, charts), however far outside the image.
inline constexpr double kMaxPixelCoordinate = 1e5;
// Counts of primitives, and points over all polylines (each point costs up to 6 vertices).
inline constexpr int kMaxPolylines = 10'000;
inline constexpr long long kMaxLinePoints = 200'000;
inline constexpr int kMaxMarkers = 100'000;
inline constexpr int kMaxFrames = 10'000;
inline constexpr int kMaxTangentPlanes = 1'000;
inline constexpr int kMaxEllipsoids = 256;  // each a 1,280-triangle shell, often translucent
inline constexpr int kMaxLabels = 10'000;
// A dashed polyline draws at most this many dashes: a longer pattern is stretched to fit.
inline constexpr int kMaxDashesPerLine = 10'000;
// Bytes of any one text (labels, titles, tick labels): Dear ImGui 1.86 draws a text with 16-bit
// indices, at most 16,383 glyphs at once.
inline constexpr int kMaxTextBytes = 1'000;
// Charts.
inline constexpr int kMaxCharts = 64;
inline constexpr int kMaxChartTicks = 50;            // x_ticks, y_ticks
inline constexpr int kMaxChartCategories = 100;      // x_tick_labels
inline constexpr long long kMaxChartPoints = 1'000'000;  // points over all chart lines
inline constexpr int kMaxChartBoxes = 1'000;
inline constexpr int kMaxChartOutliers = 10'000;     // over all boxes
inline constexpr int kMaxValueDecimals = 6;          // a matrix's value_decimals
inline constexpr int kMaxMatrixSide = 100;           // rows, columns of a chart's matrix
// A value range [low, high] (chart axes, colour ranges): in float, |low|, |high| at most
// kMaxRangeMagnitude and high - low at least kMinRangeSpan and at least kMinRelativeSpan of the
// larger magnitude, so that the range keeps ~20 bits of resolution where it is drawn.
inline constexpr double kMaxRangeMagnitude = 1e30;
inline constexpr double kMinRangeSpan = 1e-30;
inline constexpr double kMinRelativeSpan = 1e-6;
// The heatmap: field terms, and the magnitude of every number of its per-fragment form.
inline constexpr int kMaxFieldTerms = 16;
inline constexpr double kMaxFieldMagnitude = 1e30;

// Whether [low, high] is a range that can be drawn: the limits above, checked on the float
// values it is drawn with (so [0, 1e-46], which is [0, 0] in float, is not).
inline bool drawable_range(double low, double high) {
  if (!(std::abs(low) <= kMaxRangeMagnitude && std::abs(high) <= kMaxRangeMagnitude)) return false;
  const double l = static_cast<float>(low), h = static_cast<float>(high);
  const double span = h - l;
  return span >= kMinRangeSpan && span >= kMinRelativeSpan * std::max(std::abs(l), std::abs(h));
}

using Color = Eigen::Vector4f;

inline Color rgba(float r, float g, float b, float a = 1.0f) { return {r, g, b, a}; }

// ---- the field on the sphere (baked into a cube map once per field, render/field_grid.hpp, and
// looked up per fragment by shaders/sphere.frag) ----

// One quadratic form of a logarithm on S^2: term(x) = constant - 1/2 u^T precision u with
// u = Log_mu(x) = Log_e(rotation^T x) (docs/conventions.md), `rotation` = R_e^mu.
struct FieldTerm {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Matrix2f precision = Eigen::Matrix2f::Identity();
  float constant = 0.0f;
};

enum class FieldCombine {
  sum,            // sum_p term_p(x): a single Gaussian's log density (one term), or the true
                  // log-likelihood of a product of Gaussians (paper eq. 12)
  log_sum_exp,    // log sum_k exp(term_k(x)): a mixture's log density, constant_k = log pi_k + c_k
};


struct SphereField {
  FieldCombine combine = FieldCombine::sum;
  std::vector<FieldTerm> terms;  // at most kMaxFieldTerms
};

struct Heatmap {
  SphereField field;
  Colormap colormap = Colormap::paper;
  float low = 0.0f;   // value shown as the map's first colour (blue / dark purple)
  float high = 1.0f;  // value shown as the map's last colour (red / yellow)
  bool colorbar = true;
  std::string colorbar_label;
  // Contour lines of the field at contour_levels values evenly inside (low, high), ends excluded
  // (0: none), drawn per pixel from the same value the colour shows.
  int contour_levels = 0;
  Color contour_color = rgba(0.1f, 0.1f, 0.1f, 0.85f);
  float contour_width = 1.2f;  // pixels
};

// The unit sphere S^2, shaded (Lambert + a little specular), opaque or translucent, plain or
// carrying a heatmap. Drawn exactly (ray-sphere per fragment), not as a mesh.
struct SphereSurface {
  bool visible = true;
  Color color = rgba(0.82f, 0.84f, 0.88f, 1.0f);  // alpha is the opacity (also of the heatmap)
  std::optional<Heatmap> heatmap;
};

// ---- geometry ----

enum class WidthUnit { pixels, world };

// A polyline drawn as a triangle strip of real width (never glLineWidth), solid or dashed.
struct Polyline {
  std::vector<Eigen::Vector3f> points;
  Color color = rgba(0.1f, 0.1f, 0.1f);
  float width = 2.0f;
  WidthUnit width_unit = WidthUnit::pixels;
  bool closed = false;
  bool dashed = false;
  float dash_length = 0.06f;  // world arc length of a dash
  float gap_length = 0.04f;   // world arc length of a gap
};

enum class MarkerShape { disc, square, diamond, cross, ring };

// A marker of fixed pixel size at a 3-D point.
struct Marker {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Color color = rgba(0.1f, 0.1f, 0.1f);
  float size = 10.0f;  // diameter in pixels
  MarkerShape shape = MarkerShape::disc;
  Color outline = rgba(0.0f, 0.0f, 0.0f, 0.0f);  // alpha 0: no outline
};

// A translucent square patch of a plane: center + basis * [-half_size, half_size]^2.
struct TangentPlane {
  Eigen::Vector3f center = Eigen::Vector3f::UnitZ();
  Eigen::Matrix<float, 3, 2> basis = Eigen::Matrix<float, 3, 2>::Identity();  // orthonormal columns
  float half_size = 0.5f;
  Color fill = rgba(0.6f, 0.6f, 0.65f, 0.35f);
  Color border = rgba(0.3f, 0.3f, 0.35f, 0.8f);  // alpha 0: no border
  float border_width = 1.5f;                     // pixels
};

// Three axes from `origin` along the columns of `axes` (lengths included), red/green/blue.
struct Frame {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity() * 0.3f;
  float width = 3.0f;  // pixels
  std::array<Color, 3> colors = {rgba(0.85f, 0.15f, 0.15f), rgba(0.15f, 0.65f, 0.15f),
                                 rgba(0.15f, 0.25f, 0.85f)};
};

// The image of the unit sphere under x -> center + transform x (a position covariance at k
// standard deviations is transform = k * L with L L^T = Sigma).
struct Ellipsoid {
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  Eigen::Matrix3f transform = Eigen::Matrix3f::Identity();
  Color color = rgba(0.9f, 0.6f, 0.2f, 0.5f);
};

// ---- 2-D overlay (drawn with Dear ImGui's draw lists, in both contexts) ----

// How a label finds its place. fixed: the text's bottom-left corner (of its main line) is at
// anchor + offset. automatic (world-anchored labels only): the overlay places the text next to its
// anchor where it covers no other label, marker or line, if there is such a place nearby, with a
// thin leader line when it had to go further (render/label_layout.hpp); offset is ignored.
enum class LabelPlacement { fixed, automatic };

// Text at a 3-D point (projected) or at a pixel position. The text is UTF-8 and may write
// subscripts and superscripts as in TeX: "μ_{A,b}", "A∥_g^h(p)" (render/text_metrics.hpp).
struct Label {
  std::string text;
  std::optional<Eigen::Vector3f> anchor_world;  // if set, the label follows this point
  Eigen::Vector2f pixel = Eigen::Vector2f::Zero();  // anchor in pixels if anchor_world is unset
  Eigen::Vector2f offset = Eigen::Vector2f(6.0f, -6.0f);  // pixels added to the anchor
  Color color = rgba(0.05f, 0.05f, 0.05f);
  float size = 18.0f;         // font height in pixels
  bool hide_behind_sphere = true;  // world-anchored labels hidden when the opaque sphere covers them
  LabelPlacement placement = LabelPlacement::fixed;
  Color halo = rgba(1.0f, 1.0f, 1.0f, 0.0f);  // an outline around the glyphs (alpha 0: none), for
                                              // text over a heatmap
};

struct ChartLine {
  std::vector<Eigen::Vector2f> points;  // data coordinates
  Color color = rgba(0.1f, 0.3f, 0.8f);
  float width = 2.0f;
};

// One box of a boxplot at x (data coordinates): whiskers, quartiles, median, outliers.
struct ChartBox {
  float x = 0.0f;
  float half_width = 0.3f;
  float whisker_low = 0.0f, q1 = 0.0f, median = 0.0f, q3 = 0.0f, whisker_high = 0.0f;
  std::vector<float> outliers;
  Color fill = rgba(0.55f, 0.7f, 0.9f);
  Color stroke = rgba(0.1f, 0.1f, 0.1f);
};

// A matrix of coloured cells (e.g. a correlation matrix), row 0 at the top.
struct ChartMatrix {
  int rows = 0, cols = 0;
  std::vector<float> values;  // row-major, rows * cols
  Colormap colormap = Colormap::paper;
  float low = -1.0f, high = 1.0f;
  std::vector<std::string> row_labels, col_labels;
  bool show_values = false;  // each cell's value written in it, white on a dark cell
  int value_decimals = -1;   // the values' decimals (ticks.hpp's tick_label), -1: 3 significant digits
};

// A plain 2-D chart in a pixel rectangle: axes with ticks, lines, boxes, or a coloured matrix.
struct Chart {
  Eigen::Vector2f origin = Eigen::Vector2f(60.0f, 40.0f);  // top-left corner, pixels
  Eigen::Vector2f size = Eigen::Vector2f(400.0f, 300.0f);  // pixels
  std::string title, x_label, y_label;
  Eigen::Vector2f x_range = Eigen::Vector2f(0.0f, 1.0f);
  Eigen::Vector2f y_range = Eigen::Vector2f(0.0f, 1.0f);
  int x_ticks = 5, y_ticks = 5;            // at most so many ticks, at round values (ticks.hpp)
  std::vector<std::string> x_tick_labels;  // if set: categorical ticks at x = 1, 2, ...
  bool x_grid = false;                     // vertical grid lines at the x ticks
  bool x_axis_ticks = true;  // the x ticks' marks and values under the axis (a chart stacked
                             // above another may leave them to it)
  std::vector<ChartLine> lines;
  std::vector<ChartBox> boxes;
  std::optional<ChartMatrix> matrix;  // if set, the chart is the matrix (axes are not drawn)
  Color background = rgba(1.0f, 1.0f, 1.0f, 1.0f);
  Color axis_color = rgba(0.1f, 0.1f, 0.1f);
  float font_size = 16.0f;
};

struct Scene {
  Color background = rgba(1.0f, 1.0f, 1.0f, 1.0f);
  Camera camera;
  SphereSurface sphere;
  std::vector<Polyline> polylines;
  std::vector<Marker> markers;
  std::vector<TangentPlane> tangent_planes;
  std::vector<Frame> frames;
  std::vector<Ellipsoid> ellipsoids;
  std::vector<Label> labels;
  std::vector<Chart> charts;
};

}  // namespace riemlab::render
