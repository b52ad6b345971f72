// The gaussian_logpdf, mle and product entries of tests/reference/statistics.json, read at
// test time, at the tolerances of reference_statistics.hpp. The conditioning entries:
// test_reference_conditioning.cpp.
#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/reference_statistics.hpp"

namespace riemlab {
namespace {

using namespace test::stats;

// ---- Log-density (eq. 6) ------------------------------------------------------------------

template <StaticManifold M>
void check_logpdf(const char* key) {
  const json::Value& entry = test::statistics()["gaussian_logpdf"][key];
  REQUIRE(entry["manifold"].string() == M::name());
  for (const json::Value& c : cases_of(entry).as_array()) {
    INFO(c.path());
    const Gaussian<M> gaussian(vec<M::kAmbientDim>(c["mu"]), mat<M::kDim>(c["sigma"]));
    const std::vector<typename M::Point> xs = points_of<M>(c["x"]);
    const Eigen::MatrixXd log_mu_x = test::to_matrix(c["log_mu_x"]);
    const std::vector<double> log_pdf = c["log_pdf"].numbers(xs.size());
    const std::vector<double> pdf = c["pdf"].numbers(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      INFO("x[" << i << "] = " << format(xs[i]));
      CHECK_THAT(dense(M::log(gaussian.mean(), xs[i])),
                 IsNear(log_mu_x.row(static_cast<Eigen::Index>(i)).transpose(), kMapTolerance));
      CHECK(gaussian.log_density(xs[i]) == Approx(log_pdf[i]).margin(kLogDensityTolerance).epsilon(0));
      CHECK(gaussian.density(xs[i]) == Approx(pdf[i]).margin(kLogDensityTolerance).epsilon(0));
    }
  }
}

TEST_CASE("Gaussian log-density matches the reference", "[reference][statistics][logpdf]") {
  SECTION("S2") { check_logpdf<S2>("S2"); }
  SECTION("S3") { check_logpdf<S3>("S3"); }
  SECTION("R3") { check_logpdf<R3>("R3"); }
  SECTION("R1 x S2") { check_logpdf<Product<R1, S2>>("R1xS2"); }
  SECTION("R3 x S3") { check_logpdf<Product<R3, S3>>("R3xS3"); }
}

// ---- Weighted MLE (eq. 7) -----------------------------------------------------------------

// The entry's regularization: "None", or "RegularizationType.SHRINKAGE" with lambda given by the
// entry's name ("S2_shrinkage_1e-3").
Regularization regularization_of(const std::string& key, const json::Value& entry) {
  const std::string kind = entry["regularization"].string();
  if (kind == "None") return Regularization::none();
  REQUIRE(kind == "RegularizationType.SHRINKAGE");
  const std::string marker = "shrinkage_";
  const std::size_t at = key.find(marker);
  REQUIRE(at != std::string::npos);
  return Regularization::shrinkage(std::stod(key.substr(at + marker.size())));
}

template <StaticManifold M>
void check_mle(const char* key) {
  const json::Value& entry = test::statistics()["mle"][key];
  REQUIRE(entry["manifold"].string() == M::name());
  const Regularization regularization = regularization_of(key, entry);
  for (const json::Value& c : cases_of(entry).as_array()) {
    INFO(c.path());
    const std::vector<typename M::Point> xs = points_of<M>(c["x"]);
    const std::vector<double> weights = c["weights"].numbers(xs.size());
    const typename M::Point init = vec<M::kAmbientDim>(c["init_mu"]);

    MleOptions<M> tight;
    tight.gauss_newton = tight_options();
    tight.initial = init;
    const Estimate<M> t = mle<M>(xs, weights, tight);
    CHECK(c["tight"]["converged"].as_bool());
    CHECK(t.report.converged);
    CHECK_THAT(dense(t.gaussian.mean()),
               IsNearMean<M>(vec<M::kAmbientDim>(c["tight"]["mu"]), kTightTolerance));
    CHECK_THAT(dense(t.gaussian.covariance()),
               IsNear(mat<M::kDim>(c["tight"]["sigma_unregularized"]), kTightTolerance));

    MleOptions<M> loose;
    loose.initial = init;
    loose.regularization = regularization;
    const Estimate<M> o = mle<M>(xs, weights, loose);
    CHECK_THAT(dense(o.gaussian.mean()),
               IsNearMean<M>(vec<M::kAmbientDim>(c["oracle"]["mu"]), kOracleTolerance));
    CHECK_THAT(dense(o.gaussian.covariance()),
               IsNear(mat<M::kDim>(c["oracle"]["sigma"]), kOracleTolerance));
  }
}

TEST_CASE("Weighted MLE matches the reference", "[reference][statistics][mle]") {
  SECTION("S2 unweighted") { check_mle<S2>("S2_unweighted"); }
  SECTION("S2 weighted") { check_mle<S2>("S2_weighted"); }
  SECTION("S2 shrinkage") { check_mle<S2>("S2_shrinkage_1e-3"); }
  SECTION("S3 unweighted") { check_mle<S3>("S3_unweighted"); }
  SECTION("R1 x S2 unweighted") { check_mle<Product<R1, S2>>("R1xS2_unweighted"); }
}

TEST_CASE("The reference's SHRINKAGE is (1 - lambda) Sigma + lambda diag(Sigma)",
          "[reference][statistics][mle]") {
  // The oracle's sigma is the regularized covariance at the oracle's mean, which differs from the
  // tight mean by ~1e-7; its covariance entries then differ by ~1e-6 at most. At 1e-5 the formula is
  // pinned down: the other candidate, Sigma + lambda I, is off by lambda = 1e-3 on the diagonal.
  const char* key = "S2_shrinkage_1e-3";
  const json::Value& entry = test::statistics()["mle"][key];
  const Regularization shrinkage = regularization_of(key, entry);
  REQUIRE(shrinkage.kind == Regularization::Kind::Shrinkage);
  for (const json::Value& c : cases_of(entry).as_array()) {
    INFO(c.path());
    const Eigen::Matrix2d unregularized = mat<2>(c["tight"]["sigma_unregularized"]);
    const Eigen::Matrix2d oracle = mat<2>(c["oracle"]["sigma"]);
    CHECK_THAT(dense(shrinkage.apply(unregularized)), IsNear(oracle, 1e-5));
    CHECK_THAT(dense(Regularization::min_eigenvalue(shrinkage.lambda).apply(unregularized)),
               !IsNear(oracle, 1e-5));
  }
}

// ---- Product of Gaussians (eqs. 12-15) ----------------------------------------------------

template <StaticManifold M>
void check_product(const char* key) {
  const json::Value& entry = test::statistics()["product"][key];
  REQUIRE(entry["manifold"].string() == M::name());
  for (const json::Value& c : cases_of(entry).as_array()) {
    INFO(c.path());
    const std::vector<Gaussian<M>> factors = gaussians_of<M>(c);
    REQUIRE(factors.size() == c["mus"].size());
    REQUIRE(c["tight"]["init"].string() == "mus[0]");  // our default start

    for (const bool transport : {true, false}) {
      const json::Value& ref = c[transport ? "tight" : "tight_without_parallel_transport"];
      INFO(ref.path());
      ProductOptions<M> options;
      options.gauss_newton = tight_options();
      options.parallel_transport = transport;
      const Estimate<M> t = product<M>(factors, options);
      CHECK(ref["converged"].as_bool());
      CHECK(t.report.converged);
      CHECK_THAT(dense(t.gaussian.mean()),
                 IsNearMean<M>(vec<M::kAmbientDim>(ref["mu"]), kTightTolerance));
      CHECK_THAT(dense(t.gaussian.covariance()), IsNear(mat<M::kDim>(ref["sigma"]), kTightTolerance));
    }

    if (const json::Value* oracle = c.find("oracle")) {
      const Estimate<M> o = product<M>(factors);
      CHECK_THAT(dense(o.gaussian.mean()),
                 IsNearMean<M>(vec<M::kAmbientDim>((*oracle)["mu"]), kOracleTolerance));
      CHECK_THAT(dense(o.gaussian.covariance()),
                 IsNear(mat<M::kDim>((*oracle)["sigma"]), kOracleTolerance));
    }
  }
}

TEST_CASE("Product of Gaussians matches the reference, with and without transport",
          "[reference][statistics][product]") {
  SECTION("S2, two Gaussians") { check_product<S2>("S2_two"); }
  SECTION("S2, three Gaussians (tight only)") { check_product<S2>("S2_three"); }
  SECTION("S3, two Gaussians") { check_product<S3>("S3_two"); }
  SECTION("R1 x S2, two Gaussians") { check_product<Product<R1, S2>>("R1xS2_two"); }
}

TEST_CASE("Product of three Gaussians: joint, not pairwise (g1 * g2) * g3",
          "[reference][statistics][product]") {
  // docs/conventions.md: all P Gaussians are combined jointly, every transport recomputed at the
  // moving mean.
  // The reference's oracle for three Gaussians is the pairwise product; our pairwise product must
  // reproduce it, and our joint product (which matches "tight" above) must differ from it.
  const json::Value& entry = test::statistics()["product"]["S2_three"];
  for (const json::Value& c : cases_of(entry).as_array()) {
    INFO(c.path());
    const std::vector<Gaussian<S2>> g = gaussians_of<S2>(c);
    REQUIRE(g.size() == 3);
    const json::Value& sequential = c["oracle_sequential_(g1*g2)*g3"];
    const S2::Point oracle_mu = vec<3>(sequential["mu"]);

    const Gaussian<S2> g12 = product<S2>(std::vector<Gaussian<S2>>{g[0], g[1]}).gaussian;
    const Gaussian<S2> pairwise = product<S2>(std::vector<Gaussian<S2>>{g12, g[2]}).gaussian;
    CHECK_THAT(dense(pairwise.mean()), IsNear(oracle_mu, kOracleTolerance));
    CHECK_THAT(dense(pairwise.covariance()), IsNear(mat<2>(sequential["sigma"]), kOracleTolerance));

    ProductOptions<S2> tight;
    tight.gauss_newton = tight_options();
    const Gaussian<S2> joint = product<S2>(g, tight).gaussian;
    // Measured: the joint and pairwise means are 1.2e-3 and 1.6e-3 rad apart in the two cases, far
    // beyond the 1e-8 to which the joint product is pinned by "tight"; 5e-4 leaves margin for the
    // oracle's own ~1e-4 inaccuracy.
    const double apart_from_ours = S2::distance(joint.mean(), pairwise.mean());
    const double apart_from_oracle = S2::distance(joint.mean(), oracle_mu);
    INFO("joint vs our pairwise: " << apart_from_ours << ", joint vs oracle: " << apart_from_oracle);
    CHECK(apart_from_ours > 5e-4);
    CHECK(apart_from_oracle > 5e-4);
  }
}

}  // namespace
}  // namespace riemlab
