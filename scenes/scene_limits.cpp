#include "scenes/scene_limits.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>

#include "scenes/json_fields.hpp"

namespace riemlab::scenes {
namespace {

using namespace render;

#define RIEMLAB_LIMIT(name) NamedLimit{#name, static_cast<double>(name)}
constexpr std::array kLimits = {
    RIEMLAB_LIMIT(kMaxImageSide),       RIEMLAB_LIMIT(kMaxImagePixels),
    RIEMLAB_LIMIT(kMaxWorldCoordinate), RIEMLAB_LIMIT(kMinCameraDistance),
    RIEMLAB_LIMIT(kMaxCameraDistance),  RIEMLAB_LIMIT(kMinFovDeg),
    RIEMLAB_LIMIT(kMaxFovDeg),          RIEMLAB_LIMIT(kMinOrthoHeight),
    RIEMLAB_LIMIT(kMaxOrthoHeight),     RIEMLAB_LIMIT(kMaxPixelSize),
    RIEMLAB_LIMIT(kMaxFontSize),        RIEMLAB_LIMIT(kMaxPixelCoordinate),
    RIEMLAB_LIMIT(kMaxPolylines),       RIEMLAB_LIMIT(kMaxLinePoints),
    RIEMLAB_LIMIT(kMaxMarkers),         RIEMLAB_LIMIT(kMaxFrames),
    RIEMLAB_LIMIT(kMaxTangentPlanes),   RIEMLAB_LIMIT(kMaxEllipsoids),
    RIEMLAB_LIMIT(kMaxLabels),          RIEMLAB_LIMIT(kMaxDashesPerLine),
    RIEMLAB_LIMIT(kMaxTextBytes),       RIEMLAB_LIMIT(kMaxCharts),
    RIEMLAB_LIMIT(kMaxChartTicks),      RIEMLAB_LIMIT(kMaxChartCategories),
    RIEMLAB_LIMIT(kMaxChartPoints),     RIEMLAB_LIMIT(kMaxChartBoxes),
    RIEMLAB_LIMIT(kMaxChartOutliers),   RIEMLAB_LIMIT(kMaxMatrixSide),
    RIEMLAB_LIMIT(kMaxRangeMagnitude),  RIEMLAB_LIMIT(kMinRangeSpan),
    RIEMLAB_LIMIT(kMinRelativeSpan),    RIEMLAB_LIMIT(kMaxFieldTerms),
    RIEMLAB_LIMIT(kMaxFieldMagnitude),  RIEMLAB_LIMIT(kMaxGaussians),
    RIEMLAB_LIMIT(kMaxContours),        RIEMLAB_LIMIT(kMaxContourSigma),
    RIEMLAB_LIMIT(kMinVariance),        RIEMLAB_LIMIT(kMaxVariance),
    RIEMLAB_LIMIT(kMinGeodesicSamples), RIEMLAB_LIMIT(kMaxGeodesicSamples),
    RIEMLAB_LIMIT(kMinDashLength),      RIEMLAB_LIMIT(kMaxFigureListLength),
    RIEMLAB_LIMIT(kMaxFigureSplits),
};
#undef RIEMLAB_LIMIT

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

std::string indexed(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

// Walks a scene, throwing at the first value beyond the limits.
class Checker {
 public:
  explicit Checker(std::string where) : where_(std::move(where)) {}

  void scene(const Scene& s) {
    color("background", s.background);
    camera(s.camera);
    sphere(s.sphere);
    count("polylines", s.polylines.size(), kMaxPolylines);
    long long points = 0;
    for (std::size_t i = 0; i < s.polylines.size(); ++i) {
      points += static_cast<long long>(s.polylines[i].points.size());
      polyline(indexed("polylines", i), s.polylines[i]);
    }
    if (points > kMaxLinePoints) {
      fail("polylines", std::to_string(points) + " points over all polylines, at most " +
                            std::to_string(kMaxLinePoints));
    }
    count("markers", s.markers.size(), kMaxMarkers);
    for (std::size_t i = 0; i < s.markers.size(); ++i) marker(indexed("markers", i), s.markers[i]);
    count("tangent_planes", s.tangent_planes.size(), kMaxTangentPlanes);
    for (std::size_t i = 0; i < s.tangent_planes.size(); ++i) {
      plane(indexed("tangent_planes", i), s.tangent_planes[i]);
    }
    count("frames", s.frames.size(), kMaxFrames);
    for (std::size_t i = 0; i < s.frames.size(); ++i) frame(indexed("frames", i), s.frames[i]);
    count("ellipsoids", s.ellipsoids.size(), kMaxEllipsoids);
    for (std::size_t i = 0; i < s.ellipsoids.size(); ++i) {
      ellipsoid(indexed("ellipsoids", i), s.ellipsoids[i]);
    }
    count("labels", s.labels.size(), kMaxLabels);
    for (std::size_t i = 0; i < s.labels.size(); ++i) label(indexed("labels", i), s.labels[i]);
    count("charts", s.charts.size(), kMaxCharts);
    long long chart_points = 0;
    for (std::size_t i = 0; i < s.charts.size(); ++i) {
      for (const ChartLine& l : s.charts[i].lines) chart_points += static_cast<long long>(l.points.size());
      chart(indexed("charts", i), s.charts[i]);
    }
    if (chart_points > kMaxChartPoints) {
      fail("charts", std::to_string(chart_points) + " points over all chart lines, at most " +
                         std::to_string(kMaxChartPoints));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw SceneFileError(where_ + path + ": " + problem);
  }

  void count(const std::string& path, std::size_t n, long long limit) const {
    if (static_cast<long long>(n) > limit) {
      fail(path, std::to_string(n) + " elements, at most " + std::to_string(limit));
    }
  }

  void within(const std::string& path, double x, double low, double high) const {
    if (!(x >= low && x <= high)) {
      fail(path, number(x) + " is outside [" + number(low) + ", " + number(high) + "]");
    }
  }

  void positive_at_most(const std::string& path, double x, double high) const {
    if (!(x > 0.0 && x <= high)) fail(path, number(x) + " is outside (0, " + number(high) + "]");
  }

  template <class Derived>
  void bounded(const std::string& path, const Eigen::MatrixBase<Derived>& v, double limit) const {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double x = v.reshaped()(i);
      if (!(std::abs(x) <= limit)) {
        fail(path, "entry " + number(x) + " is beyond +-" + number(limit));
      }
    }
  }

  void position(const std::string& path, const Eigen::Vector3f& p) const {
    bounded(path, p, kMaxWorldCoordinate);
  }

  void pixel(const std::string& path, const Eigen::Vector2f& p) const {
    bounded(path, p, kMaxPixelCoordinate);
  }

  void color(const std::string& path, const Color& c) const {
    for (int i = 0; i < 4; ++i) {
      if (!(c[i] >= 0.0f && c[i] <= 1.0f)) fail(path, "colour channels must lie in [0, 1]");
    }
  }

  void text(const std::string& path, const std::string& t) const {
    if (t.size() > static_cast<std::size_t>(kMaxTextBytes)) {
      fail(path, "a text of " + std::to_string(t.size()) + " bytes, at most " +
                     std::to_string(kMaxTextBytes));
    }
  }

  void range(const std::string& path, double low, double high) const {
    if (!drawable_range(low, high)) {
      std::string message = "[";  // (in steps: GCC 12 warns -Wrestrict on "[" + std::string)
      message += number(low) + ", " + number(high) + "] is not a range that can be drawn: " +
                 "it needs |low|, |high| <= " + number(kMaxRangeMagnitude) +
                 " and, in float, high - low >= " + number(kMinRangeSpan) + " and >= " +
                 number(kMinRelativeSpan) + " x max(|low|, |high|)";
      fail(path, message);
    }
  }

  void camera(const Camera& c) const {
    within("camera.azimuth_deg", c.azimuth_deg, -360.0, 360.0);
    within("camera.elevation_deg", c.elevation_deg, -90.0, 90.0);
    within("camera.distance", c.distance, kMinCameraDistance, kMaxCameraDistance);
    bounded("camera.target", c.target, kMaxWorldCoordinate);
    within("camera.fov_deg", c.fov_deg, kMinFovDeg, kMaxFovDeg);
    within("camera.ortho_height", c.ortho_height, kMinOrthoHeight, kMaxOrthoHeight);
  }

  void sphere(const SphereSurface& s) const {
    color("sphere.color", s.color);
    if (!s.heatmap) return;
    const Heatmap& h = *s.heatmap;
    count("sphere.heatmap.terms", h.field.terms.size(), kMaxFieldTerms);
    for (std::size_t i = 0; i < h.field.terms.size(); ++i) {
      const FieldTerm& t = h.field.terms[i];
      const std::string at = indexed("sphere.heatmap.terms", i);
      bounded(at + ".rotation", t.rotation, 1.0 + 1e-3);
      bounded(at + ".precision", t.precision, kMaxFieldMagnitude);
      if (!(std::abs(t.constant) <= kMaxFieldMagnitude)) {
        fail(at + ".constant", number(t.constant) + " is beyond +-" + number(kMaxFieldMagnitude));
      }
    }
    range("sphere.heatmap.range", h.low, h.high);
    text("sphere.heatmap.label", h.colorbar_label);
  }

  void polyline(const std::string& path, const Polyline& l) const {
    for (std::size_t i = 0; i < l.points.size(); ++i) position(indexed(path + ".points", i), l.points[i]);
    color(path + ".color", l.color);
    positive_at_most(path + ".width", l.width,
                     l.width_unit == WidthUnit::pixels ? kMaxPixelSize : kMaxWorldCoordinate);
    if (l.dashed) {
      within(path + ".dash", l.dash_length, 1e-30, kMaxWorldCoordinate);
      within(path + ".gap", l.gap_length, 1e-30, kMaxWorldCoordinate);
    }
  }

  void marker(const std::string& path, const Marker& m) const {
    position(path + ".position", m.position);
    color(path + ".color", m.color);
    color(path + ".outline", m.outline);
    positive_at_most(path + ".size", m.size, kMaxPixelSize);
  }

  void plane(const std::string& path, const TangentPlane& p) const {
    position(path + ".center", p.center);
    bounded(path + ".basis", p.basis, 1.0 + 1e-3);
    positive_at_most(path + ".half_size", p.half_size, kMaxWorldCoordinate);
    color(path + ".fill", p.fill);
    color(path + ".border", p.border);
    within(path + ".border_width", p.border_width, 0.0, kMaxPixelSize);
  }

  void frame(const std::string& path, const Frame& f) const {
    position(path + ".origin", f.origin);
    bounded(path + ".axes", f.axes, kMaxWorldCoordinate);
    positive_at_most(path + ".width", f.width, kMaxPixelSize);
    for (std::size_t k = 0; k < 3; ++k) color(indexed(path + ".colors", k), f.colors[k]);
  }

  void ellipsoid(const std::string& path, const Ellipsoid& e) const {
    position(path + ".center", e.center);
    bounded(path + ".transform", e.transform, kMaxWorldCoordinate);
    // Its normals are drawn with the inverse transpose of the transform.
    const Eigen::Matrix3d t = e.transform.cast<double>();
    const double det = t.determinant();
    if (!(std::abs(det) > 0.0) || !t.inverse().allFinite() ||
        !(t.inverse().cwiseAbs().maxCoeff() <= kMaxFieldMagnitude)) {
      fail(path + ".transform", "is singular (determinant " + number(det) + ")");
    }
    color(path + ".color", e.color);
  }

  void label(const std::string& path, const Label& l) const {
    text(path + ".text", l.text);
    if (l.anchor_world) position(path + ".at", *l.anchor_world);
    pixel(path + ".pixel", l.pixel);
    pixel(path + ".offset", l.offset);
    color(path + ".color", l.color);
    positive_at_most(path + ".size", l.size, kMaxFontSize);
  }

  void chart(const std::string& path, const Chart& c) const {
    pixel(path + ".origin", c.origin);
    pixel(path + ".size", c.size);
    if (!(c.size.x() > 0.0f && c.size.y() > 0.0f)) fail(path + ".size", "must be positive");
    text(path + ".title", c.title);
    text(path + ".x_label", c.x_label);
    text(path + ".y_label", c.y_label);
    range(path + ".x_range", c.x_range.x(), c.x_range.y());
    range(path + ".y_range", c.y_range.x(), c.y_range.y());
    within(path + ".x_ticks", c.x_ticks, 0, kMaxChartTicks);
    within(path + ".y_ticks", c.y_ticks, 0, kMaxChartTicks);
    count(path + ".x_tick_labels", c.x_tick_labels.size(), kMaxChartCategories);
    for (std::size_t i = 0; i < c.x_tick_labels.size(); ++i) {
      text(indexed(path + ".x_tick_labels", i), c.x_tick_labels[i]);
    }
    for (std::size_t i = 0; i < c.lines.size(); ++i) {
      const ChartLine& l = c.lines[i];
      const std::string at = indexed(path + ".lines", i);
      for (std::size_t j = 0; j < l.points.size(); ++j) {
        bounded(indexed(at + ".points", j), l.points[j], kMaxRangeMagnitude);
      }
      color(at + ".color", l.color);
      positive_at_most(at + ".width", l.width, kMaxPixelSize);
    }
    count(path + ".boxes", c.boxes.size(), kMaxChartBoxes);
    std::size_t outliers = 0;
    for (std::size_t i = 0; i < c.boxes.size(); ++i) {
      const ChartBox& b = c.boxes[i];
      const std::string at = indexed(path + ".boxes", i);
      const Eigen::Matrix<float, 7, 1> values =
          (Eigen::Matrix<float, 7, 1>() << b.x, b.half_width, b.whisker_low, b.q1, b.median, b.q3,
           b.whisker_high).finished();
      bounded(at, values, kMaxRangeMagnitude);
      for (float o : b.outliers) {
        if (!(std::abs(o) <= kMaxRangeMagnitude)) fail(at + ".outliers", number(o) + " is too large");
      }
      outliers += b.outliers.size();
      color(at + ".fill", b.fill);
      color(at + ".stroke", b.stroke);
    }
    count(path + ".boxes[].outliers", outliers, kMaxChartOutliers);
    if (c.matrix) {
      const ChartMatrix& m = *c.matrix;
      const std::string at = path + ".matrix";
      within(at + ".rows", m.rows, 0, kMaxMatrixSide);
      within(at + ".cols", m.cols, 0, kMaxMatrixSide);
      for (float v : m.values) {
        if (!(std::abs(v) <= kMaxRangeMagnitude)) fail(at + ".values", number(v) + " is too large");
      }
      range(at + ".range", m.low, m.high);
      count(at + ".row_labels", m.row_labels.size(), kMaxMatrixSide);
      count(at + ".col_labels", m.col_labels.size(), kMaxMatrixSide);
      for (const std::string& s : m.row_labels) text(at + ".row_labels", s);
      for (const std::string& s : m.col_labels) text(at + ".col_labels", s);
    }
    color(path + ".background", c.background);
    color(path + ".axis_color", c.axis_color);
    positive_at_most(path + ".font_size", c.font_size, kMaxFontSize);
  }

  std::string where_;
};

}  // namespace

std::span<const NamedLimit> all_limits() { return kLimits; }

void check_drawable(const render::Scene& scene, const std::string& where) {
  Checker(where).scene(scene);
}

}  // namespace riemlab::scenes
