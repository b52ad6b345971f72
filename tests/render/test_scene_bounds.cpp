// The limits of a scene are checked by walking render/scene_fields.hpp: every bounded number of
// the field list, every colour and every list with a length limit is checked, and a value beyond
// its bound is named by its path. The walk here collects them from the list itself, so a field
// listed with a bound is covered without a new line of test.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "render/scene_fields.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/scene_limits.hpp"

using namespace riemlab;
using namespace riemlab::render;
using Catch::Matchers::Contains;

namespace {

// A scene within its limits with at least one of everything: each list one element long, each
// optional set.
Scene one_of_each() {
  Scene s;
  s.sphere.heatmap.emplace();
  s.sphere.heatmap->field.terms.emplace_back();
  s.polylines.push_back({{Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 1, 0)}});
  s.markers.emplace_back();
  s.tangent_planes.emplace_back();
  s.frames.emplace_back();
  s.ellipsoids.emplace_back();
  Label label;
  label.text = "x";
  label.anchor_world = Eigen::Vector3f(0, 0, 1);
  s.labels.push_back(label);
  Chart chart;
  chart.x_tick_labels = {"a"};
  chart.lines.push_back({{Eigen::Vector2f(0.5f, 0.5f)}});
  ChartBox box;
  box.outliers = {0.5f};
  chart.boxes.push_back(box);
  chart.matrix = ChartMatrix{1, 1, {0.0f}, Colormap::paper, -1.0f, 1.0f, {"r"}, {"c"}, false};
  s.charts.push_back(chart);
  return s;
}


// Walks a scene over the field list and counts what it can break: every number with a bound
// (set to NaN; an integer below its bound), every colour (a channel set to 2), every list with a length limit (grown past
// it). With `target` set, breaks the target-th of them and keeps its path.
class Breaker {
 public:
  explicit Breaker(std::optional<int> target = std::nullopt) : target_(target) {}

  int count = 0;
  std::string broken;  // the path of what was broken

  template <class T>
  void walk(const std::string& path, const T& cx, const FieldBound& bound) {
    T& x = const_cast<T&>(cx);  // the scene is not const; for_each_field lends const references
    const bool bounded = bound.kind != FieldBound::Kind::none;
    if constexpr (std::is_same_v<T, Color>) {
      if (here(path)) x[1] = 2.0f;
    } else if constexpr (std::is_same_v<T, bool> || std::is_enum_v<T> || std::is_same_v<T, std::string>) {
    } else if constexpr (std::is_floating_point_v<T>) {
      if (bounded && here(path)) x = std::nanf("");
    } else if constexpr (std::is_integral_v<T>) {
      // Below its bound's lowest value (-1 where that is 0 or the bound is not an interval).
      if (bounded && here(path))
        x = bound.kind == FieldBound::Kind::within ? static_cast<T>(std::floor(bound.low)) - 1 : -1;
    } else if constexpr (std::is_base_of_v<Eigen::DenseBase<T>, T>) {
      if (bounded && here(path)) x(0, 0) = std::nanf("");
    } else if constexpr (IsFieldList<T>::value) {
      REQUIRE(!x.empty());  // one_of_each holds one of everything
      FieldBound each = bound;
      each.max_count = kFree.max_count;
      walk(path + "[0]", x[0], each);
      if constexpr (requires { x.resize(1); }) {
        if (bound.max_count < 1'000'000 && here(path)) x.resize(static_cast<std::size_t>(bound.max_count) + 1, x[0]);
      }
    } else if constexpr (requires { x.has_value(); }) {
      REQUIRE(x.has_value());
      walk(path, *x, bound);
    } else {
      for_each_field(x, [&](const char* name, const auto& v, const FieldBound& b) {
        walk(path.empty() ? std::string(name) : path + "." + name, v, b);
      });
    }
  }

 private:
  bool here(const std::string& path) {
    const bool hit = target_ && count == *target_;
    if (hit) broken = path;
    ++count;
    return hit;
  }

  std::optional<int> target_;
};

}  // namespace

TEST_CASE("check_drawable checks every bound of the field list and names its path", "[limits][schema]") {
  Scene valid = one_of_each();
  REQUIRE_NOTHROW(scenes::check_drawable(valid));
  Breaker counter;
  counter.walk("", valid, kFree);
  CHECK(counter.count > 70);
  for (int i = 0; i < counter.count; ++i) {
    Scene scene = one_of_each();
    Breaker breaker(i);
    breaker.walk("", scene, kFree);
    INFO(breaker.broken);
    CHECK_THROWS_WITH(scenes::check_drawable(scene, "where: "), Contains("where: " + breaker.broken + ":"));
  }
}

TEST_CASE("check_drawable checks the conditions between fields", "[limits][schema]") {
  Scene scene = one_of_each();
  SECTION("a width in pixels and a width in world units") {
    scene.polylines[0].width = 1010.0f;  // pixels: at most 1024
    CHECK_NOTHROW(scenes::check_drawable(scene));
    scene.polylines[0].width_unit = WidthUnit::world;
    CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("polylines[0].width: 1010 is outside (0, 1000]"));
  }
  SECTION("a dash only when dashed") {
    scene.polylines[0].dash_length = 0.0f;
    CHECK_NOTHROW(scenes::check_drawable(scene));
    scene.polylines[0].dashed = true;
    CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("polylines[0].dash_length"));
  }
  SECTION("a heatmap's and a matrix's colour range") {
    scene.sphere.heatmap->high = scene.sphere.heatmap->low;
    CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("sphere.heatmap.range: [0, 0] is not a range"));
    scene.sphere.heatmap->high = 1.0f;
    scene.charts[0].matrix->low = 2.0f;
    CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("charts[0].matrix.range"));
  }
  SECTION("a singular ellipsoid") {
    scene.ellipsoids[0].transform.col(2).setZero();
    CHECK_THROWS_WITH(scenes::check_drawable(scene), Contains("ellipsoids[0].transform: is singular"));
  }
}
