// The toy example of Sec. IV (Fig. 5): deterministic, well fitted, and the reproduction goes from
// the new start point to the new end point.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/linalg/symmetric_eigen.hpp"
#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"

namespace riemlab {
namespace {

using test::dense;
using test::IsNear;

const toy::ToyExample& example() {
  static const toy::ToyExample e = toy::make_toy_example();
  return e;
}

// The largest standard deviation of a Gaussian on S2, in radians.
double largest_sd(const Gaussian<S2>& g) {
  return std::sqrt(symmetric_eigen<2>(g.covariance()).values.maxCoeff());
}

TEST_CASE("toy example: sizes, EM convergence, and determinism") {
  const auto& e = example();
  const toy::ToyExampleOptions o;
  REQUIRE(e.demonstrations.size() == 4);
  for (const auto& d : e.demonstrations) CHECK(d.size() == static_cast<std::size_t>(o.points_per_demonstration));
  REQUIRE(e.local_models.size() == 2);
  REQUIRE(e.reproduction.global_models.size() == 2);
  REQUIRE(e.reproduction.frame_gmr.size() == 2);
  REQUIRE(e.reproduction.product.size() == static_cast<std::size_t>(o.reproduction_steps));
  for (int j = 0; j < 2; ++j) {
    INFO("frame " << j << ": " << e.em_reports[j].to_string());
    CHECK(e.local_models[j].size() == 3);
    CHECK(e.em_reports[j].converged());
    const auto& l = e.em_reports[j].average_log_likelihood;
    for (std::size_t s = 1; s < l.size(); ++s) CHECK(l[s] >= l[s - 1]);
    // Local data: every demonstration starts (frame 0) or ends (frame 1) at the origin e.
    const std::size_t n = o.points_per_demonstration;
    for (std::size_t m = 0; m < 4; ++m) {
      const auto& x = e.local_data[j][m * n + (j == 0 ? 0 : n - 1)];
      CHECK_THAT(dense(x.tail<3>()), IsNear(S2::origin(), 1e-9));
    }
  }
  // The same options give the same numbers.
  const toy::ToyExample again = toy::make_toy_example();
  CHECK_THAT(dense(again.reproduction.product[37].gaussian.mean()),
             IsNear(e.reproduction.product[37].gaussian.mean(), 0.0));
  CHECK_THAT(dense(again.demonstrations[2][50]), IsNear(e.demonstrations[2][50], 0.0));
}

// Tolerance: the reproduction at t = 0 (t = T) is a Gaussian whose mean should be at the new
// start (end) point. Two things move it off: GMR in the start frame is a local linear-Gaussian
// fit over the first time bin, not an interpolation of the (exactly known) start, and the product
// with the broad end-frame Gaussian pulls it slightly. Both are small compared with the
// reproduction's own spread; we require the point to lie within 2 standard deviations (largest
// axis) of the reproduced Gaussian and within 0.05 rad (about 3 degrees) absolutely.
TEST_CASE("toy example: the reproduction starts at the new start point and ends at the new end point") {
  const auto& e = example();
  const toy::ToyExampleOptions o;
  const auto& first = e.reproduction.product.front().gaussian;
  const auto& last = e.reproduction.product.back().gaussian;
  const double d_start = S2::distance(first.mean(), o.new_start);
  const double d_end = S2::distance(last.mean(), o.new_end);
  WARN("toy reproduction: start off by " << d_start << " rad (sd " << largest_sd(first)
       << "), end off by " << d_end << " rad (sd " << largest_sd(last) << ")");
  CHECK(d_start < 0.05);
  CHECK(d_end < 0.05);
  CHECK(d_start < 2.0 * largest_sd(first));
  CHECK(d_end < 2.0 * largest_sd(last));
  // The new start and end are far apart, so this is not trivially satisfied.
  CHECK(S2::distance(o.new_start, o.new_end) > 0.5);
  // The reproduction moves smoothly: consecutive means are close.
  double largest_jump = 0.0;
  for (std::size_t s = 1; s < e.reproduction.product.size(); ++s)
    largest_jump = std::max(largest_jump, S2::distance(e.reproduction.product[s - 1].gaussian.mean(),
                                                       e.reproduction.product[s].gaussian.mean()));
  CHECK(largest_jump < 0.1);
  for (const auto& p : e.reproduction.product) CHECK(p.report.converged);
}

TEST_CASE("toy example: for other seeds too the reproduction joins the new start and end points") {
  // Looser than for the default example: some seeds give demonstrations whose first time bin is
  // more curved, so the start frame's linear-in-time components miss the start by more; still
  // within 2 standard deviations and 0.1 rad.
  for (std::uint32_t seed : {1u, 2u, 4u, 5u}) {
    toy::ToyExampleOptions o;
    o.seed = seed;
    const toy::ToyExample e = toy::make_toy_example(o);
    const auto& first = e.reproduction.product.front().gaussian;
    const auto& last = e.reproduction.product.back().gaussian;
    INFO("seed " << seed);
    CHECK(S2::distance(first.mean(), o.new_start) < std::min(0.1, 2.0 * largest_sd(first)));
    CHECK(S2::distance(last.mean(), o.new_end) < std::min(0.1, 2.0 * largest_sd(last)));
  }
}

TEST_CASE("toy example: bad options are rejected") {
  toy::ToyExampleOptions o;
  o.demonstrations = 0;
  CHECK_THROWS_AS(toy::make_toy_example(o), DataError);
  o = {};
  o.new_start = S2::Point(0, 0, 2);
  CHECK_THROWS_AS(toy::make_toy_example(o), DomainError);
}

TEST_CASE("toy example: models learnt once, then reproduced for moved frames, equal the whole run") {
  toy::ToyExampleOptions learnt_for;
  const toy::ToyExample learnt = toy::learn_toy_example(learnt_for);
  toy::ToyExampleOptions moved = learnt_for;
  moved.new_start = S2::exp_e(S2::Tangent(0.1, 0.6));
  moved.new_end = S2::exp_e(S2::Tangent(0.7, 0.2));
  moved.reproduction_steps = 40;
  toy::ToyExample reused = learnt;
  toy::reproduce_toy_example(reused, moved);
  const toy::ToyExample whole = toy::make_toy_example(moved);
  REQUIRE(reused.reproduction.product.size() == 40);
  REQUIRE(whole.reproduction.product.size() == 40);
  for (std::size_t k = 0; k < 40; ++k) {
    CHECK(reused.times[k] == whole.times[k]);
    CHECK(reused.reproduction.product[k].gaussian.mean() == whole.reproduction.product[k].gaussian.mean());
    CHECK(reused.reproduction.product[k].gaussian.covariance() ==
          whole.reproduction.product[k].gaussian.covariance());
  }
}

}  // namespace
}  // namespace riemlab
