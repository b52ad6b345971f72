// Every case of tests/reference/manifold_maps.json, read at test time: the maps of Table I on
// S^2, S^3, R^3 and the product R^3 x S^3 x S^2 x R^1 agree with the independent reference
// implementation to 1e-12 (they are closed forms: only rounding separates two correct codes).
// S^3 maps are compared exactly as given, without the quaternion sign freedom: the reference
// follows the same conventions (w first, acos* logarithm, docs/conventions.md), so the signs
// must agree too.
#include <catch2/catch.hpp>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/reference.hpp"

namespace riemlab {
namespace {

using test::IsNear;
using test::mat;
using test::vec;

constexpr double kMapTolerance = 1e-12;

const json::Value& cases_of(const char* manifold, const char* map) {
  const json::Value& cases = test::manifold_maps()[manifold][map];
  REQUIRE(cases.size() > 0);  // an empty list would make the test pass vacuously
  return cases;
}

// The maps shared by both spheres, on manifold M with point key `point` ("x" on S^2, "q" on S^3).
template <StaticManifold M>
void check_sphere_maps(const char* manifold, const char* point) {
  constexpr int N = M::kAmbientDim;
  constexpr int D = M::kDim;
  for (const json::Value& c : cases_of(manifold, "exp_e").as_array()) {
    INFO(c.path());
    CHECK_THAT(test::dense(M::exp_e(vec<D>(c["v"]))), IsNear(vec<N>(c[point]), kMapTolerance));
    // exp_e is Exp at the origin.
    CHECK_THAT(test::dense(M::exp(M::origin(), vec<D>(c["v"]))),
               IsNear(vec<N>(c[point]), kMapTolerance));
  }
  for (const json::Value& c : cases_of(manifold, "log_e").as_array()) {
    INFO(c.path());
    CHECK_THAT(test::dense(M::log_e(vec<N>(c[point]))), IsNear(vec<D>(c["v"]), kMapTolerance));
    CHECK_THAT(test::dense(M::log(M::origin(), vec<N>(c[point]))),
               IsNear(vec<D>(c["v"]), kMapTolerance));
  }
  for (const json::Value& c : cases_of(manifold, "exp_g").as_array()) {
    INFO(c.path());
    CHECK_THAT(test::dense(M::exp(vec<N>(c["g"]), vec<D>(c["v"]))),
               IsNear(vec<N>(c[point]), kMapTolerance));
  }
  for (const json::Value& c : cases_of(manifold, "log_g").as_array()) {
    INFO(c.path());
    CHECK_THAT(test::dense(M::log(vec<N>(c["g"]), vec<N>(c[point]))),
               IsNear(vec<D>(c["v"]), kMapTolerance));
  }
  for (const json::Value& c : cases_of(manifold, "action").as_array()) {
    INFO(c.path());
    CHECK_THAT(test::dense(M::action(vec<N>(c["g"]), vec<N>(c["h"]), vec<N>(c["p"]))),
               IsNear(vec<N>(c["result"]), kMapTolerance));
  }
  for (const json::Value& c : cases_of(manifold, "parallel_transport").as_array()) {
    INFO(c.path());
    const typename M::Matrix r = M::transport(vec<N>(c["g"]), vec<N>(c["h"]));
    CHECK_THAT(test::dense(r), IsNear(mat<D>(c["R"]), kMapTolerance));
    CHECK_THAT(test::dense(r * vec<D>(c["v"])), IsNear(vec<D>(c["v_transported"]), kMapTolerance));
  }
}

TEST_CASE("S2 maps match the reference (exp_e, log_e, exp_g, log_g, action, transport)",
          "[reference][maps][S2]") {
  check_sphere_maps<S2>("S2", "x");
}

TEST_CASE("S3 maps match the reference (exp_e, log_e, exp_g, log_g, action, transport)",
          "[reference][maps][S3]") {
  check_sphere_maps<S3>("S3", "q");
}

TEST_CASE("S3 log_g of the reference's dot(g, q) < 0 cases is also Log_g(-q)",
          "[reference][maps][S3]") {
  // The acos* logarithm (footnote 2) makes Log_g blind to the sign of q: -q is the same rotation.
  int negative = 0;
  for (const json::Value& c : cases_of("S3", "log_g").as_array()) {
    INFO(c.path());
    const S3::Point g = vec<4>(c["g"]), q = vec<4>(c["q"]);
    if (g.dot(q) < 0.0) ++negative;
    CHECK_THAT(test::dense(S3::log(g, S3::Point(-q))), IsNear(vec<3>(c["v"]), kMapTolerance));
  }
  CHECK(negative >= 1);  // the reference does exercise the negative-dot branch
}

TEST_CASE("R3 maps match the reference", "[reference][maps][R3]") {
  for (const json::Value& c : cases_of("R3", "all").as_array()) {
    INFO(c.path());
    const R3::Point g = vec<3>(c["g"]), h = vec<3>(c["h"]), x = vec<3>(c["x"]);
    CHECK_THAT(test::dense(R3::exp(g, vec<3>(c["v"]))), IsNear(vec<3>(c["exp_g_v"]), kMapTolerance));
    CHECK_THAT(test::dense(R3::log(g, x)), IsNear(vec<3>(c["log_g_x"]), kMapTolerance));
    CHECK_THAT(test::dense(R3::action(g, h, x)), IsNear(vec<3>(c["action_x_g_h"]), kMapTolerance));
    CHECK_THAT(test::dense(R3::transport(g, h)), IsNear(mat<3>(c["R"]), kMapTolerance));
  }
}

TEST_CASE("R3 x S3 x S2 x R1 maps match the reference, factor by factor", "[reference][maps][product]") {
  using P = Product<R3, S3, S2, R1>;
  const json::Value& entry = test::manifold_maps()["R3xS3xS2xR1"];
  REQUIRE(entry["manifold"].string() == P::name());
  const json::Value& cases = entry["cases"];
  REQUIRE(cases.size() > 0);
  for (const json::Value& c : cases.as_array()) {
    INFO(c.path());
    const P::Point g = vec<11>(c["g"]), h = vec<11>(c["h"]);
    const P::Point x = P::exp(g, vec<9>(c["v"]));
    CHECK_THAT(test::dense(x), IsNear(vec<11>(c["exp_g_v"]), kMapTolerance));
    CHECK_THAT(test::dense(P::log(g, x)), IsNear(vec<9>(c["log_g_of_exp"]), kMapTolerance));
    CHECK_THAT(test::dense(P::log(h, x)), IsNear(vec<9>(c["log_h_of_exp"]), kMapTolerance));
    CHECK_THAT(test::dense(P::transport(g, h)), IsNear(mat<9>(c["R_g_to_h"]), kMapTolerance));
  }
}

}  // namespace
}  // namespace riemlab
