// The gmr, tp_transform_R1xS2, tpgmm_reproduction_R1xS2 and em_R1xS2 entries of
// tests/reference/statistics.json, read at test time. Tolerances:
//   closed forms (responsibilities, task parameters) 1e-10: a few rounded terms each;
//   "tight" results 1e-8: the reference ran Gauss-Newton to |Delta| < 1e-12 and so do we here;
//   "oracle" results 1e-3: the reference library's own loops, stopped at looser thresholds;
//   EM: after the time-based initialisation and after one EM step 1e-8 (closed-form binning,
//     then weighted MLEs run to 1e-12); the final model 1e-3 (the reference's M-step loops stop
//     at their own looser threshold, and it returns the model one M step past its last
//     likelihood, see test "em_R1xS2 final").
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/mixture/json_models.hpp"
#include "tests/support/reference.hpp"

namespace riemlab {
namespace {

using test::dense;
using test::gmm_of;
using test::IsNear;
using test::IsNearUpToSign;
using test::mat;
using test::vec;

using R1S2 = Product<R1, S2>;
using R1S3 = Product<R1, S3>;

constexpr double kClosedFormTolerance = 1e-10;
constexpr double kTightTolerance = 1e-8;
constexpr double kOracleTolerance = 1e-3;
constexpr double kOracleProductTolerance = 3e-3;
constexpr double kReferenceMleTolerance = 1e-4;  // the reference's MLE loop: |Delta|^2 < 1e-8
constexpr double kTightGaussNewton = 1e-12;  // statistics.json: tight_tolerance_norm_delta

GaussNewtonOptions tight() { return {kTightGaussNewton, 200, true}; }
// The reference's GMR: tight loops, and its shortcut for components with h_i < 1e-5.
GmrOptions tight_gmr() { return {ConditionOptions{tight(), true}, tight(), 1e-5}; }

const json::Value& entry(const char* name) { return test::statistics()[name]; }

template <StaticManifold M>
test::NearMatcher IsNearMean(const typename M::Point& expected, double tolerance) {
  if constexpr (std::is_same_v<M, S3>) return IsNearUpToSign(expected, tolerance);
  return IsNear(expected, tolerance);
}

TEST_CASE("tp_transform_R1xS2: eqs. (26)-(27) per component equal the reference", "[reference]") {
  const json::Value& cases = entry("tp_transform_R1xS2")["cases"];
  REQUIRE(cases.size() >= 1);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    INFO("case " << c);
    const json::Value& k = cases.at(c);
    const TaskParameters<R1S2> frame(mat<3>(k["A"]), vec<4>(k["b"]));
    const Gmm<R1S2> moved = frame.to_global(gmm_of<R1S2>(k["gmm"]));
    const Gmm<R1S2> expected = gmm_of<R1S2>(k["result"]);
    for (std::size_t i = 0; i < moved.size(); ++i) {
      INFO("component " << i);
      CHECK(moved.prior(i) == Approx(expected.prior(i)).margin(1e-15));
      CHECK_THAT(dense(moved.component(i).mean()),
                 IsNear(expected.component(i).mean(), kClosedFormTolerance));
      CHECK_THAT(dense(moved.component(i).covariance()),
                 IsNear(expected.component(i).covariance(), kClosedFormTolerance));
    }
  }
}

template <class P>
void check_gmr_entry(const json::Value& e) {
  using Out = typename Gmr<P, 0>::Output;
  REQUIRE(e["input_index"].integer() == 0);
  REQUIRE(e["output_index"].integer() == 1);
  const json::Value& cases = e["cases"];
  REQUIRE(cases.size() >= 1);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Gmm<P> gmm = gmm_of<P>(cases.at(c)["gmm"]);
    REQUIRE(gmm.size() == static_cast<std::size_t>(e["K"].integer()));
    const Gmr<P, 0> gmr(gmm, tight_gmr());
    const json::Value& queries = cases.at(c)["queries"];
    REQUIRE(queries.size() >= 1);
    std::vector<typename R1::Point> inputs;
    for (std::size_t q = 0; q < queries.size(); ++q)
      inputs.push_back(R1::Point::Constant(queries.at(q)["t"].number()));
    const auto batch = gmr(inputs);  // the batch call answers them all
    REQUIRE(batch.size() == queries.size());
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const json::Value& query = queries.at(q);
      INFO("case " << c << ", query " << q << ", t = " << query["t"].number());
      const GmrResult<Out>& r = batch[q];
      CHECK_THAT(dense(Eigen::Map<const Eigen::VectorXd>(r.responsibilities.data(), r.responsibilities.size())),
                 IsNear(test::to_vector(query["h"]), kClosedFormTolerance));
      const json::Value& t = query["tight"];
      CHECK_THAT(dense(r.gaussian.mean()), IsNearMean<Out>(test::to_vector(t["mu"]), kTightTolerance));
      CHECK_THAT(dense(r.gaussian.covariance()), IsNear(test::to_matrix(t["sigma"]), kTightTolerance));
      CHECK(r.mean_report.converged);
      // The iteration count depends on the starting point of (22-23): ours (the most responsible
      // component's conditional mean) never needs more than the reference's (component 0's) + 1.
      CHECK(r.mean_report.iterations <= t["iterations_mean"].integer() + 1);
      const json::Value& o = query["oracle"];
      CHECK_THAT(dense(r.gaussian.mean()), IsNearMean<Out>(test::to_vector(o["mu"]), kOracleTolerance));
      CHECK_THAT(dense(r.gaussian.covariance()), IsNear(test::to_matrix(o["sigma"]), kOracleTolerance));
      // The single call gives the same answer as the batch.
      const GmrResult<Out> single = gmr(inputs[q]);
      CHECK_THAT(dense(single.gaussian.mean()), IsNear(r.gaussian.mean(), 0.0));
    }
  }
}

TEST_CASE("gmr R1xS2: responsibilities, tight and oracle results equal the reference", "[reference]") {
  check_gmr_entry<R1S2>(entry("gmr")["R1xS2"]);
}

TEST_CASE("gmr R1xS3: responsibilities, tight and oracle results equal the reference", "[reference]") {
  check_gmr_entry<R1S3>(entry("gmr")["R1xS3"]);
}

TEST_CASE("tpgmm_reproduction_R1xS2: moved GMMs, per-frame GMR and product equal the reference",
          "[reference]") {
  const json::Value& cases = entry("tpgmm_reproduction_R1xS2")["cases"];
  REQUIRE(cases.size() >= 1);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const json::Value& k = cases.at(c);
    std::vector<Gmm<R1S2>> local;
    std::vector<TaskParameters<R1S2>> frames;
    for (std::size_t j = 0; j < k["frames"].size(); ++j) {
      const json::Value& f = k["frames"].at(j);
      local.push_back(gmm_of<R1S2>(f["gmm_local"]));
      frames.emplace_back(mat<3>(f["A"]), vec<4>(f["b"]));
    }
    std::vector<R1::Point> times;
    for (std::size_t s = 0; s < k["steps"].size(); ++s)
      times.push_back(R1::Point::Constant(k["steps"].at(s)["t"].number()));
    const TpGmm<R1S2, 0> model(local, TpGmmOptions{tight_gmr(), tight(), true});
    const auto out = model.reproduce(frames, times);
    for (std::size_t j = 0; j < frames.size(); ++j) {
      INFO("case " << c << ", frame " << j);
      CHECK(test::gmm_difference(out.global_models[j],
                                 gmm_of<R1S2>(k["frames"].at(j)["gmm_global"])) <= kClosedFormTolerance);
    }
    for (std::size_t s = 0; s < times.size(); ++s) {
      const json::Value& step = k["steps"].at(s);
      INFO("case " << c << ", step " << s << ", t = " << times[s][0]);
      for (const char* kind : {"tight", "oracle"}) {
        INFO(kind);
        const bool is_tight = std::string(kind) == "tight";
        const double tol = is_tight ? kTightTolerance : kOracleTolerance;
        const double product_tol = is_tight ? kTightTolerance : kOracleProductTolerance;
        const json::Value& r = step[kind];
        for (std::size_t j = 0; j < frames.size(); ++j) {
          INFO("frame " << j);
          CHECK_THAT(dense(out.frame_gmr[j][s].gaussian.mean()),
                     IsNear(test::to_vector(r["gmr_frame"].at(j)["mu"]), tol));
          CHECK_THAT(dense(out.frame_gmr[j][s].gaussian.covariance()),
                     IsNear(test::to_matrix(r["gmr_frame"].at(j)["sigma"]), tol));
        }
        CHECK_THAT(dense(out.product[s].gaussian.mean()),
                   IsNear(test::to_vector(r["product"]["mu"]), product_tol));
        CHECK_THAT(dense(out.product[s].gaussian.covariance()),
                   IsNear(test::to_matrix(r["product"]["sigma"]), product_tol));
      }
    }
  }
}

// ---- EM --------------------------------------------------------------------------------------

// The settings string of the entry, checked so that a changed reference is noticed:
// init_time_based(t, data, reg_lambda=1e-3, SHRINKAGE); fit(data, convthres=1e-5, maxsteps=100,
// minsteps=5, reg_lambda=1e-3, SHRINKAGE).
EmOptions reference_em_options() {
  EmOptions o;
  o.tolerance = 1e-5;
  o.max_steps = 100;
  o.min_steps = 5;
  o.regularization = Regularization::shrinkage(1e-3);
  o.mle = GaussNewtonOptions{kReferenceMleTolerance, 100, true};
  return o;
}

Gmm<R1S2> reference_initial_gmm(const std::vector<R1S2::Point>& data, int k) {
  TimeBasedOptions<R1S2> init;
  init.regularization = Regularization::shrinkage(1e-3);
  init.bins = TimeBins::ReferenceHalfOpen;
  init.mean = GaussNewtonOptions{kReferenceMleTolerance, 100, true};
  init.initial_mean = R1S2::origin();
  return init_time_based<0, R1S2>(data, k, init);
}

TEST_CASE("em_R1xS2: settings are the ones this test reproduces", "[reference]") {
  CHECK(entry("em_R1xS2")["settings"].string() ==
        "init_time_based(t, data, reg_lambda=1e-3, SHRINKAGE); fit(data, convthres=1e-5, "
        "maxsteps=100, minsteps=5, reg_lambda=1e-3, SHRINKAGE)");
}

TEST_CASE("em_R1xS2: time-based initialisation and one EM step equal the reference tightly",
          "[reference]") {
  const json::Value& e = entry("em_R1xS2");
  const int k = e["K"].integer();
  for (std::size_t c = 0; c < e["cases"].size(); ++c) {
    INFO("case " << c);
    const json::Value& cs = e["cases"].at(c);
    const auto data = test::points_of<R1S2>(cs["data"]);
    REQUIRE(data.size() == static_cast<std::size_t>(cs["n_demos"].integer() * cs["points_per_demo"].integer()));
    const Gmm<R1S2> init = reference_initial_gmm(data, k);
    CHECK(test::gmm_difference(init, gmm_of<R1S2>(cs["after_init_time_based"])) <= kClosedFormTolerance);
    EmOptions one = reference_em_options();
    one.max_steps = 1;
    const EmFit<R1S2> step = fit_em<R1S2>(data, init, one);
    REQUIRE(step.report.steps == 1);
    CHECK(test::gmm_difference(step.gmm, gmm_of<R1S2>(cs["after_1_em_step"])) <= kClosedFormTolerance);
    // The reference's trace starts with the likelihood of the initial model; its values are the
    // NEGATIVE average log-likelihood (the name says so; EM makes them decrease).
    const double l0 = -cs["avg_neg_loglik_trace"].at(0).number();
    CHECK(step.report.average_log_likelihood[0] == Approx(l0).margin(1e-10));
    CHECK(step.report.average_log_likelihood[1] ==
          Approx(-cs["avg_neg_loglik_trace"].at(1).number()).margin(1e-10));
  }
}

TEST_CASE("em_R1xS2: the fit to convergence equals the reference's trace and final model",
          "[reference]") {
  const json::Value& e = entry("em_R1xS2");
  const int k = e["K"].integer();
  for (std::size_t c = 0; c < e["cases"].size(); ++c) {
    INFO("case " << c);
    const json::Value& cs = e["cases"].at(c);
    const auto data = test::points_of<R1S2>(cs["data"]);
    const EmFit<R1S2> fit = fit_em<R1S2>(data, reference_initial_gmm(data, k), reference_em_options());
    INFO(fit.report.to_string());
    CHECK(fit.report.converged());
    const std::vector<double> ref = cs["avg_neg_loglik_trace"].numbers();
    const auto& ours = fit.report.average_log_likelihood;
    // The reference stops at the same test (|L_s - L_{s-1}| < 1e-5 after step 5) but does not
    // keep the last likelihood in its trace: ours has one more entry.
    CHECK(ours.size() == ref.size() + 1);
    for (std::size_t s = 0; s < std::min(ours.size(), ref.size()); ++s) {
      INFO("step " << s);
      CHECK(ours[s] == Approx(-ref[s]).margin(1e-10));
    }
    for (std::size_t s = 1; s < ours.size(); ++s) CHECK(ours[s] >= ours[s - 1]);
    // The reference returns the model after one more M step than its last likelihood; ours is the
    // model of our last likelihood. One M step so close to convergence moves it by < 1e-3.
    const Gmm<R1S2> expected = gmm_of<R1S2>(cs["final"]);
    const double d = test::gmm_difference(fit.gmm, expected);
    INFO("largest difference to the reference's final model: " << d);
    CHECK(d <= kOracleTolerance);
    EmOptions one = reference_em_options();
    one.max_steps = 1;
    const EmFit<R1S2> extra = fit_em<R1S2>(data, fit.gmm, one);
    const double d_extra = test::gmm_difference(extra.gmm, expected);
    INFO("with the reference's extra M step: " << d_extra);
    CHECK(d_extra <= kTightTolerance);
    WARN("case " << c << ": " << fit.report.to_string() << "; final vs reference " << d
                 << ", with one extra M step " << d_extra);
  }
}

}  // namespace
}  // namespace riemlab
