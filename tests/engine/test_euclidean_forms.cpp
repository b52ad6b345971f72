// On R^3 and R^1 x R^2 the log-density, the weighted MLE and the product are their closed
// Euclidean forms (euclidean_forms.hpp; R^2 x R^1 x R^3: test_euclidean_forms_6d.cpp).
#include <catch2/catch.hpp>

#include "tests/engine/euclidean_forms.hpp"

namespace riemlab {
namespace {

using namespace test::euclidean;

TEMPLATE_TEST_CASE("On R^d the log-density is the closed form", "[paper][euclidean]",
                   R3, (Product<R1, R2>)) {
  check_log_density<TestType>();
}

TEMPLATE_TEST_CASE("On R^d the weighted MLE is the weighted sample mean and covariance",
                   "[paper][euclidean]", R3, (Product<R1, R2>)) {
  check_mle<TestType>();
}

TEMPLATE_TEST_CASE("On R^d the product is the information-form closed form", "[paper][euclidean]",
                   R3, (Product<R1, R2>)) {
  check_product<TestType>();
}

}  // namespace
}  // namespace riemlab
