// The conditioning entries of tests/reference/statistics.json, read at test time, at the
// tolerances of reference_statistics.hpp: one input factor given, with and without parallel
// transport (eqs. 16-18). Apart from the other statistics: four product manifolds of conditioning
// instantiate the engine again each (a minute and 1.6 GB of compiler in one file).
#include <catch2/catch.hpp>

#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/reference_statistics.hpp"

namespace riemlab {
namespace {

using namespace test::stats;

// ---- Conditioning (eqs. 16-18) ------------------------------------------------------------

template <class P>
void check_conditioning(const char* key) {
  using C = Conditioner<P, 0>;
  using In = typename C::Input;
  using Out = typename C::Output;
  const json::Value& entry = test::statistics()["conditioning"][key];
  REQUIRE(entry["manifold"].string() == P::name());
  REQUIRE(entry["input_index"].integer() == 0);  // the only split used below: factor 0 given
  REQUIRE(entry["output_index"].integer() == 1);
  for (const json::Value& c : cases_of(entry).as_array()) {
    const Gaussian<P> joint(vec<P::kAmbientDim>(c["mu"]), mat<P::kDim>(c["sigma"]));
    REQUIRE(c["queries"].size() > 0);
    for (const json::Value& q : c["queries"].as_array()) {
      INFO(q.path());
      const typename In::Point x_in = vec<In::kAmbientDim>(q["x_in"]);

      for (const bool transport : {true, false}) {
        const json::Value* ref = q.find(transport ? "tight" : "tight_without_parallel_transport");
        if (ref == nullptr) continue;  // S2 x R1 -> R1: transport is the identity on R1
        INFO(ref->path());
        ConditionOptions options;
        options.gauss_newton = tight_options();
        options.parallel_transport = transport;
        if ((*ref)["converged"].as_bool()) {
          const Estimate<Out> t = C(joint, options)(x_in);
          CHECK(t.report.converged);
          CHECK_THAT(dense(t.gaussian.mean()),
                     IsNearMean<Out>(vec<Out::kAmbientDim>((*ref)["mu"]), kTightTolerance));
          CHECK_THAT(dense(t.gaussian.covariance()),
                     IsNear(mat<Out::kDim>((*ref)["sigma"]), kTightTolerance));
        } else {
          // The reference capped the loop and reported no convergence; its last iterate is the
          // state of a chaotic map and is not compared. We must report the same failure.
          options.gauss_newton.max_iterations = (*ref)["iterations"].integer();
          options.gauss_newton.throw_if_not_converged = false;
          const Estimate<Out> t = C(joint, options)(x_in);
          CHECK_FALSE(t.report.converged);
          CHECK(t.report.iterations == options.gauss_newton.max_iterations);
        }
      }

      const json::Value& oracle = q["oracle"];
      const Estimate<Out> o = condition<0>(joint, x_in);
      CHECK_THAT(dense(o.gaussian.mean()),
                 IsNearMean<Out>(vec<Out::kAmbientDim>(oracle["mu"]), kOracleTolerance));
      CHECK_THAT(dense(o.gaussian.covariance()),
                 IsNear(mat<Out::kDim>(oracle["sigma"]), kOracleTolerance));
    }
  }
}

TEST_CASE("Conditioning matches the reference, with and without transport",
          "[reference][statistics][conditioning]") {
  SECTION("R1 x S2: time to S2") { check_conditioning<Product<R1, S2>>("R1xS2_time_to_S2"); }
  SECTION("S2 x R1: S2 to R1") { check_conditioning<Product<S2, R1>>("S2xR1_S2_to_R1"); }
  SECTION("S2 x S2: S2 to S2") { check_conditioning<Product<S2, S2>>("S2xS2_S2_to_S2"); }
  SECTION("R1 x S3: time to S3") { check_conditioning<Product<R1, S3>>("R1xS3_time_to_S3"); }
}

}  // namespace
}  // namespace riemlab
