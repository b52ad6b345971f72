// Property tests of the maps of Table I on S^2 x S^2 and the products of the pose models
// (R^3 x S^3, the bimanual R^3 x S^3 x R^3 x S^3): random cases, zero and tiny tangent
// vectors, and right next to each factor's injectivity radius: the identities of
// manifold_properties.hpp, which test_manifold_properties.cpp checks on the spheres, R^3,
// R^1 x S^2 and a nested product; in a file of their own, so that each file compiles in under
// 800 MB.
#include <catch2/catch.hpp>

#include "tests/engine/manifold_properties.hpp"

namespace riemlab {
namespace {

using namespace test::properties;

TEMPLATE_TEST_CASE("Table I identities hold on random cases", "[properties][random]", S2xS2,
                   R3xS3, Bimanual) {
  check_random_cases<TestType>();
}

TEMPLATE_TEST_CASE("Table I identities hold for zero and tiny (1e-8) tangent vectors",
                   "[properties][edge]", S2xS2, R3xS3, Bimanual) {
  check_zero_and_tiny_cases<TestType>();
}

TEMPLATE_TEST_CASE("Log_g(Exp_g(v)) = v right next to each factor's injectivity radius",
                   "[properties][edge]", S2xS2, R3xS3, Bimanual) {
  check_near_injectivity_radius<TestType>();
}

}  // namespace
}  // namespace riemlab
