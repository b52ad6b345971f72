// On R^d Gaussian conditioning (eqs. 16-18) is the closed Gaussian form, with and without
// parallel transport (the identity there), given one factor (several factors:
// test_euclidean_conditioning_inputs.cpp; the check: euclidean_conditioning.hpp).
#include <catch2/catch.hpp>

#include <random>

#include "tests/engine/euclidean_conditioning.hpp"

namespace riemlab {
namespace {

using namespace test::euclidean;

TEST_CASE("On R^d conditioning is the closed Gaussian form, given one factor",
          "[paper][euclidean][conditioning]") {
  std::mt19937_64 rng(20170113);
  SECTION("R1 x R2, given the R1 factor") {
    check_euclidean_conditioning<Product<R1, R2>, 0>(rng, {0}, {1, 2});
  }
  SECTION("R2 x R1 x R3, given the R1 factor (an output split in two)") {
    check_euclidean_conditioning<Product<R2, R1, R3>, 1>(rng, {2}, {0, 1, 3, 4, 5});
  }
}

}  // namespace
}  // namespace riemlab
