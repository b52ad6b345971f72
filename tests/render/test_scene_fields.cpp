// render/scene_fields.hpp lists every field of every struct of a render::Scene: a field added to
// one of them and not listed there fails here (each struct's fields are counted as the number of
// initialisers its aggregate takes, and compared with the fields for_each_field visits).
#include <catch2/catch.hpp>

#include <string>
#include <utility>

#include "render/scene_fields.hpp"

namespace riemlab::render {
namespace {

// Converts to any type: T{AnyField, ..., AnyField} is valid exactly up to T's number of fields.
struct AnyField {
  template <class T>
  operator T() const;  // never called: only in unevaluated contexts
};

template <class T, class... A>
constexpr int aggregate_fields() {
  if constexpr (requires { T{std::declval<A>()..., std::declval<AnyField>()}; })
    return aggregate_fields<T, A..., AnyField>();
  else
    return static_cast<int>(sizeof...(A));
}

template <class T>
int listed_fields() {
  int n = 0;
  for_each_field(T{}, [&](const char*, const auto&, const FieldBound&) { ++n; });
  return n;
}

template <class T>
void check(const char* name) {
  INFO(name);
  static_assert(std::is_aggregate_v<T>);
  CHECK(listed_fields<T>() == aggregate_fields<T>());
}

TEST_CASE("scene_fields.hpp lists every field of every scene struct", "[render][schema]") {
  check<Camera>("Camera");
  check<FieldTerm>("FieldTerm");
  check<SphereField>("SphereField");
  check<Heatmap>("Heatmap");
  check<SphereSurface>("SphereSurface");
  check<Polyline>("Polyline");
  check<Marker>("Marker");
  check<TangentPlane>("TangentPlane");
  check<Frame>("Frame");
  check<Ellipsoid>("Ellipsoid");
  check<Label>("Label");
  check<ChartLine>("ChartLine");
  check<ChartBox>("ChartBox");
  check<ChartMatrix>("ChartMatrix");
  check<Chart>("Chart");
  check<Scene>("Scene");
}

TEST_CASE("the field counter sees a field that is not listed", "[render][schema]") {
  struct WithExtra {
    Polyline line;
    float extra = 0.0f;
  };
  CHECK(aggregate_fields<WithExtra>() == 2);
  CHECK(aggregate_fields<Polyline>() == 8);
}

}  // namespace
}  // namespace riemlab::render
