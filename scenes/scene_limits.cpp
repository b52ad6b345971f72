#include "scenes/scene_limits.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/LU>

#include "render/scene_fields.hpp"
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

// Where a value sits in the scene, e.g. polylines[3].points[7]: a chain of the walk's own frames,
// written out only for the message of a value that fails.
struct Path {
  const Path* parent = nullptr;
  std::string_view name;  // a field's name; empty for the index-th element of a list
  std::size_t index = 0;

  Path field(std::string_view n) const { return {this, n, 0}; }
  Path element(std::size_t i) const { return {this, {}, i}; }
  std::string text() const {
    std::string out = parent ? parent->text() : std::string();
    if (name.empty()) return parent ? out + "[" + std::to_string(index) + "]" : out;
    return out.empty() ? std::string(name) : out + "." + std::string(name);
  }
};

template <class T>
concept HasFields = requires(const T& x) { for_each_field(x, [](const char*, const auto&, const FieldBound&) {}); };
template <class T>
concept Dense = std::is_base_of_v<Eigen::DenseBase<T>, T>;

// Walks a scene by its field list (render/scene_fields.hpp), checking each value against its
// type (colours, texts) and its bound, and each struct's conditions between fields (below);
// throws at the first value beyond the limits.
class Checker {
 public:
  explicit Checker(std::string where) : where_(std::move(where)) {}

  template <class T>
  void check(const Path& path, const T& x, const FieldBound& bound) {
    if constexpr (std::is_same_v<T, Color>) {
      for (int i = 0; i < 4; ++i) {
        if (!(x[i] >= 0.0f && x[i] <= 1.0f)) fail(path, "colour channels must lie in [0, 1]");
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      text(path, x);
    } else if constexpr (std::is_same_v<T, bool> || std::is_enum_v<T>) {
      // any value of its type
    } else if constexpr (std::is_arithmetic_v<T>) {
      value(path, static_cast<double>(x), bound, "");
    } else if constexpr (Dense<T>) {
      for (Eigen::Index i = 0; i < x.size(); ++i) value(path, static_cast<double>(x.reshaped()(i)), bound, "entry ");
    } else if constexpr (IsFieldList<T>::value) {
      count(path, x.size(), bound.max_count);
      FieldBound each = bound;
      each.max_count = kFree.max_count;
      for (std::size_t i = 0; i < x.size(); ++i) check(path.element(i), x[i], each);
    } else if constexpr (requires { x.has_value(); }) {
      if (x) check(path, *x, bound);
    } else {
      static_assert(HasFields<T>, "a scene struct without a field list in render/scene_fields.hpp");
      for_each_field(x, [&](const char* name, const auto& v, const FieldBound& b) { check(path.field(name), v, b); });
      between_fields(path, x);
    }
  }

 private:
  [[noreturn]] void fail(const Path& path, const std::string& problem) const {
    throw SceneFileError(where_ + path.text() + ": " + problem);
  }

  void count(const Path& path, std::size_t n, long long limit) const {
    if (static_cast<long long>(n) > limit) {
      fail(path, std::to_string(n) + " elements, at most " + std::to_string(limit));
    }
  }

  void value(const Path& path, double x, const FieldBound& b, const char* what) const {
    using Kind = FieldBound::Kind;
    if (b.kind == Kind::within && !(x >= b.low && x <= b.high))
      fail(path, what + number(x) + " is outside [" + number(b.low) + ", " + number(b.high) + "]");
    if (b.kind == Kind::positive_at_most && !(x > 0.0 && x <= b.high))
      fail(path, what + number(x) + " is outside (0, " + number(b.high) + "]");
    if (b.kind == Kind::magnitude && !(std::abs(x) <= b.high))
      fail(path, what + number(x) + " is beyond +-" + number(b.high));
  }

  void text(const Path& path, const std::string& t) const {
    if (t.size() > static_cast<std::size_t>(kMaxTextBytes)) {
      fail(path, "a text of " + std::to_string(t.size()) + " bytes, at most " +
                     std::to_string(kMaxTextBytes));
    }
  }

  void range(const Path& path, double low, double high) const {
    if (!drawable_range(low, high)) {
      std::string message = "[";  // (in steps: GCC 12 warns -Wrestrict on "[" + std::string)
      message += number(low) + ", " + number(high) + "] is not a range that can be drawn: " +
                 "it needs |low|, |high| <= " + number(kMaxRangeMagnitude) +
                 " and, in float, high - low >= " + number(kMinRangeSpan) + " and >= " +
                 number(kMinRelativeSpan) + " x max(|low|, |high|)";
      fail(path, message);
    }
  }

  // The conditions between fields of one struct; none for most.
  template <class T>
  void between_fields(const Path&, const T&) const {}

  void between_fields(const Path& path, const Scene& s) const {
    long long points = 0, chart_points = 0;
    for (const Polyline& l : s.polylines) points += static_cast<long long>(l.points.size());
    if (points > kMaxLinePoints) {
      fail(path.field("polylines"), std::to_string(points) + " points over all polylines, at most " +
                                        std::to_string(kMaxLinePoints));
    }
    for (const Chart& c : s.charts)
      for (const ChartLine& l : c.lines) chart_points += static_cast<long long>(l.points.size());
    if (chart_points > kMaxChartPoints) {
      fail(path.field("charts"), std::to_string(chart_points) + " points over all chart lines, at most " +
                                     std::to_string(kMaxChartPoints));
    }
  }

  void between_fields(const Path& path, const Heatmap& h) const { range(path.field("range"), h.low, h.high); }

  void between_fields(const Path& path, const Polyline& l) const {
    const double widest = l.width_unit == WidthUnit::pixels ? kMaxPixelSize : kMaxWorldCoordinate;
    value(path.field("width"), l.width, positive_at_most(widest), "");
    if (l.dashed) {
      value(path.field("dash_length"), l.dash_length, within(1e-30, kMaxWorldCoordinate), "");
      value(path.field("gap_length"), l.gap_length, within(1e-30, kMaxWorldCoordinate), "");
    }
  }

  void between_fields(const Path& path, const Ellipsoid& e) const {
    // Its normals are drawn with the inverse transpose of the transform.
    const Eigen::Matrix3d t = e.transform.cast<double>();
    const double det = t.determinant();
    if (!(std::abs(det) > 0.0) || !t.inverse().allFinite() ||
        !(t.inverse().cwiseAbs().maxCoeff() <= kMaxFieldMagnitude)) {
      fail(path.field("transform"), "is singular (determinant " + number(det) + ")");
    }
  }

  void between_fields(const Path& path, const ChartMatrix& m) const { range(path.field("range"), m.low, m.high); }

  void between_fields(const Path& path, const Chart& c) const {
    if (!(c.size.x() > 0.0f && c.size.y() > 0.0f)) fail(path.field("size"), "must be positive");
    range(path.field("x_range"), c.x_range.x(), c.x_range.y());
    range(path.field("y_range"), c.y_range.x(), c.y_range.y());
    std::size_t outliers = 0;
    for (const ChartBox& b : c.boxes) outliers += b.outliers.size();
    count(path.field("boxes[].outliers"), outliers, kMaxChartOutliers);
  }

  std::string where_;
};

}  // namespace

std::span<const NamedLimit> all_limits() { return kLimits; }

void check_drawable(const render::Scene& scene, const std::string& where) {
  Checker(where).check(Path{}, scene, kFree);
}

}  // namespace riemlab::scenes
