// Every case of the reference (manifold_maps.json, statistics.json) on the run-time path alone:
// the manifold built from the entry's own name (Manifold::parse("R1 x S2")), points as columns of
// dynamic matrices, Gaussian<Manifold>, mle, product, Conditioner<Manifold>, Gmr<Manifold>,
// TaskParameters<Manifold>, TpGmm<Manifold>, init_time_based and fit_em, at the tolerances of
// reference_statistics.hpp and test_mixture_reference.cpp. (The typed tests run the same engine
// through engine/typed/: their numbers are these, bit for bit.)
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/engine/reference_statistics.hpp"

namespace riemlab {
namespace {

using namespace test::stats;
using test::to_matrix;
using test::to_vector;
using M = riemlab::Manifold;

constexpr double kClosedFormTolerance = 1e-10;
constexpr double kOracleProductTolerance = 3e-3;

// Rows of the reference (one point per row) as the engine's columns.
Eigen::MatrixXd columns_of(const json::Value& rows) { return to_matrix(rows).transpose(); }

// A mean compared up to sign on S^3 alone (q and -q are the same rotation).
test::NearMatcher near_mean(const M& m, const Eigen::VectorXd& expected, double tolerance) {
  if (m.key() == "S3") return IsNearUpToSign(expected, tolerance);
  return IsNear(expected, tolerance);
}

const json::Value& cases_in(const json::Value& entry) { return cases_of(entry); }

// A list of cases that must not be empty (an empty list would make a test pass vacuously).
const json::Value::Array& listed(const json::Value& cases) {
  REQUIRE(cases.size() > 0);
  return cases.as_array();
}

GaussNewtonOptions tight() { return tight_options(); }

// ---- Table I ---------------------------------------------------------------------------------

TEST_CASE("Run-time S2, S3, R3: every map of manifold_maps.json", "[runtime][reference][maps]") {
  for (const char* name : {"S2", "S3"}) {
    const M m = M::parse(name);
    const char* point = m.key() == "S2" ? "x" : "q";
    const json::Value& maps = test::manifold_maps()[name];
    for (const json::Value& c : listed(maps["exp_e"])) {
      INFO(c.path());
      CHECK_THAT(dense(m.exp(m.origin(), to_vector(c["v"]))), IsNear(to_vector(c[point]), kMapTolerance));
    }
    for (const json::Value& c : listed(maps["log_e"])) {
      INFO(c.path());
      CHECK_THAT(dense(m.log(m.origin(), to_vector(c[point]))), IsNear(to_vector(c["v"]), kMapTolerance));
    }
    for (const json::Value& c : listed(maps["exp_g"])) {
      INFO(c.path());
      CHECK_THAT(dense(m.exp(to_vector(c["g"]), to_vector(c["v"]))),
                 IsNear(to_vector(c[point]), kMapTolerance));
    }
    for (const json::Value& c : listed(maps["log_g"])) {
      INFO(c.path());
      CHECK_THAT(dense(m.log(to_vector(c["g"]), to_vector(c[point]))),
                 IsNear(to_vector(c["v"]), kMapTolerance));
    }
    for (const json::Value& c : listed(maps["action"])) {
      INFO(c.path());
      CHECK_THAT(dense(m.action(to_vector(c["g"]), to_vector(c["h"]), to_vector(c["p"]))),
                 IsNear(to_vector(c["result"]), kMapTolerance));
    }
    for (const json::Value& c : listed(maps["parallel_transport"])) {
      INFO(c.path());
      const Eigen::MatrixXd r = m.transport(to_vector(c["g"]), to_vector(c["h"]));
      CHECK_THAT(dense(r), IsNear(to_matrix(c["R"]), kMapTolerance));
      CHECK_THAT(dense(r * to_vector(c["v"])), IsNear(to_vector(c["v_transported"]), kMapTolerance));
    }
  }
  const M r3 = M::parse("R3");
  for (const json::Value& c : listed(test::manifold_maps()["R3"]["all"])) {
    INFO(c.path());
    const Eigen::VectorXd g = to_vector(c["g"]), h = to_vector(c["h"]), x = to_vector(c["x"]);
    CHECK_THAT(dense(r3.exp(g, to_vector(c["v"]))), IsNear(to_vector(c["exp_g_v"]), kMapTolerance));
    CHECK_THAT(dense(r3.log(g, x)), IsNear(to_vector(c["log_g_x"]), kMapTolerance));
    CHECK_THAT(dense(r3.action(g, h, x)), IsNear(to_vector(c["action_x_g_h"]), kMapTolerance));
    CHECK_THAT(dense(r3.transport(g, h)), IsNear(to_matrix(c["R"]), kMapTolerance));
  }
}

TEST_CASE("Run-time R3 x S3 x S2 x R1, parsed from the reference's name: every map",
          "[runtime][reference][maps]") {
  const json::Value& entry = test::manifold_maps()["R3xS3xS2xR1"];
  const M m = M::parse(entry["manifold"].string());  // "R3 x S3 x S2 x R1"
  REQUIRE(m.key() == "R3xS3xS2xR1");
  REQUIRE(m.ambient_dim() == 11);
  REQUIRE(m.dim() == 9);
  for (const json::Value& c : cases_in(entry).as_array()) {
    INFO(c.path());
    const Eigen::VectorXd g = to_vector(c["g"]), h = to_vector(c["h"]);
    const Eigen::VectorXd x = m.exp(g, to_vector(c["v"]));
    CHECK_THAT(dense(x), IsNear(to_vector(c["exp_g_v"]), kMapTolerance));
    CHECK_THAT(dense(m.log(g, x)), IsNear(to_vector(c["log_g_of_exp"]), kMapTolerance));
    CHECK_THAT(dense(m.log(h, x)), IsNear(to_vector(c["log_h_of_exp"]), kMapTolerance));
    CHECK_THAT(dense(m.transport(g, h)), IsNear(to_matrix(c["R_g_to_h"]), kMapTolerance));
  }
}

// ---- The Gaussian, MLE, product, conditioning ------------------------------------------------

TEST_CASE("Run-time Gaussian log-density: every gaussian_logpdf entry",
          "[runtime][reference][statistics]") {
  for (const auto& [key, entry] : test::statistics()["gaussian_logpdf"].as_object()) {
    const M m = M::parse(entry["manifold"].string());
    for (const json::Value& c : cases_in(entry).as_array()) {
      INFO(c.path());
      const Gaussian<M> g(m, to_vector(c["mu"]), to_matrix(c["sigma"]));
      const Eigen::MatrixXd x = columns_of(c["x"]);
      const Eigen::MatrixXd logs = to_matrix(c["log_mu_x"]);
      const std::vector<double> log_pdf = c["log_pdf"].numbers(x.cols());
      Eigen::VectorXd batch(x.cols());
      log_density_many(g, x, batch);
      for (Eigen::Index i = 0; i < x.cols(); ++i) {
        CHECK_THAT(dense(m.log(g.mean(), x.col(i))), IsNear(logs.row(i).transpose(), kMapTolerance));
        CHECK(g.log_density(x.col(i)) == Approx(log_pdf[i]).margin(kLogDensityTolerance).epsilon(0));
        CHECK(batch[i] == g.log_density(x.col(i)));  // the batch is the per-point map, bit for bit
      }
    }
  }
}

Regularization regularization_of(const std::string& key, const json::Value& entry) {
  if (entry["regularization"].string() == "None") return Regularization::none();
  return Regularization::shrinkage(std::stod(key.substr(key.find("shrinkage_") + 10)));
}

TEST_CASE("Run-time weighted MLE: every mle entry", "[runtime][reference][statistics]") {
  for (const auto& [key, entry] : test::statistics()["mle"].as_object()) {
    const M m = M::parse(entry["manifold"].string());
    for (const json::Value& c : cases_in(entry).as_array()) {
      INFO(c.path());
      const Eigen::MatrixXd x = columns_of(c["x"]);
      const std::vector<double> w = c["weights"].numbers(x.cols());
      MleOptions<M> options{tight(), Regularization::none(), to_vector(c["init_mu"])};
      const Estimate<M> t = mle(m, x, w, options);
      CHECK(t.report.converged);
      CHECK_THAT(dense(t.gaussian.mean()), near_mean(m, to_vector(c["tight"]["mu"]), kTightTolerance));
      CHECK_THAT(dense(t.gaussian.covariance()),
                 IsNear(to_matrix(c["tight"]["sigma_unregularized"]), kTightTolerance));
      options = {GaussNewtonOptions{}, regularization_of(key, entry), to_vector(c["init_mu"])};
      const Estimate<M> o = mle(m, x, w, options);
      CHECK_THAT(dense(o.gaussian.mean()), near_mean(m, to_vector(c["oracle"]["mu"]), kOracleTolerance));
      CHECK_THAT(dense(o.gaussian.covariance()), IsNear(to_matrix(c["oracle"]["sigma"]), kOracleTolerance));
    }
  }
}

TEST_CASE("Run-time product of Gaussians: every product entry, with and without transport",
          "[runtime][reference][statistics]") {
  for (const auto& [key, entry] : test::statistics()["product"].as_object()) {
    const M m = M::parse(entry["manifold"].string());
    for (const json::Value& c : cases_in(entry).as_array()) {
      INFO(c.path());
      std::vector<Gaussian<M>> factors;
      const Eigen::MatrixXd mus = columns_of(c["mus"]);
      for (Eigen::Index p = 0; p < mus.cols(); ++p)
        factors.emplace_back(m, mus.col(p), to_matrix(c["sigmas"].at(p)));
      for (const bool transport : {true, false}) {
        const json::Value& ref = c[transport ? "tight" : "tight_without_parallel_transport"];
        const Estimate<M> t = product(factors, ProductOptions<M>{tight(), transport, {}});
        CHECK(t.report.converged);
        CHECK_THAT(dense(t.gaussian.mean()), near_mean(m, to_vector(ref["mu"]), kTightTolerance));
        CHECK_THAT(dense(t.gaussian.covariance()), IsNear(to_matrix(ref["sigma"]), kTightTolerance));
      }
      if (const json::Value* oracle = c.find("oracle")) {
        const Estimate<M> o = product(factors);
        CHECK_THAT(dense(o.gaussian.mean()), near_mean(m, to_vector((*oracle)["mu"]), kOracleTolerance));
        CHECK_THAT(dense(o.gaussian.covariance()), IsNear(to_matrix((*oracle)["sigma"]), kOracleTolerance));
      }
    }
  }
}

TEST_CASE("Run-time conditioning: every conditioning entry, with and without transport",
          "[runtime][reference][statistics]") {
  for (const auto& [key, entry] : test::statistics()["conditioning"].as_object()) {
    const M m = M::parse(entry["manifold"].string());
    const std::vector<int> inputs{static_cast<int>(entry["input_index"].integer())};
    for (const json::Value& c : cases_in(entry).as_array()) {
      const Gaussian<M> joint(m, to_vector(c["mu"]), to_matrix(c["sigma"]));
      for (const json::Value& q : c["queries"].as_array()) {
        INFO(q.path());
        const Eigen::VectorXd x_in = to_vector(q["x_in"]);
        for (const bool transport : {true, false}) {
          const json::Value* ref = q.find(transport ? "tight" : "tight_without_parallel_transport");
          if (ref == nullptr) continue;
          ConditionOptions options{tight(), transport};
          const bool converged = (*ref)["converged"].as_bool();
          if (!converged) {
            options.gauss_newton.max_iterations = (*ref)["iterations"].integer();
            options.gauss_newton.throw_if_not_converged = false;
          }
          const Conditioner<M> conditioner(joint, inputs, options);
          const Estimate<M> t = conditioner(x_in);
          CHECK(t.report.converged == converged);
          if (!converged) continue;
          const M& out = conditioner.output();
          CHECK_THAT(dense(t.gaussian.mean()), near_mean(out, to_vector((*ref)["mu"]), kTightTolerance));
          CHECK_THAT(dense(t.gaussian.covariance()), IsNear(to_matrix((*ref)["sigma"]), kTightTolerance));
        }
        const Estimate<M> o = condition(joint, inputs, x_in);
        const M out = m.sub(std::vector<int>{static_cast<int>(entry["output_index"].integer())});
        CHECK(o.gaussian.manifold() == out);
        CHECK_THAT(dense(o.gaussian.mean()), near_mean(out, to_vector(q["oracle"]["mu"]), kOracleTolerance));
        CHECK_THAT(dense(o.gaussian.covariance()), IsNear(to_matrix(q["oracle"]["sigma"]), kOracleTolerance));
      }
    }
  }
}

// ---- GMR, task parameters, TP-GMM, EM ----------------------------------------------------------

Gmm<M> gmm_of(const M& m, const json::Value& g) {
  const Eigen::MatrixXd mus = columns_of(g["mus"]);
  std::vector<Gaussian<M>> components;
  for (Eigen::Index k = 0; k < mus.cols(); ++k)
    components.emplace_back(m, mus.col(k), to_matrix(g["sigmas"].at(k)));
  return Gmm<M>(g["priors"].numbers(), std::move(components));
}

double gmm_difference(const Gmm<M>& a, const Gmm<M>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, std::abs(a.prior(k) - b.prior(k)));
    d = std::max(d, (a.component(k).mean() - b.component(k).mean()).cwiseAbs().maxCoeff());
    d = std::max(d, (a.component(k).covariance() - b.component(k).covariance()).cwiseAbs().maxCoeff());
  }
  return d;
}

// The reference's GMR: tight loops and its shortcut for components with h_i < 1e-5.
GmrOptions tight_gmr() { return {ConditionOptions{tight(), true}, tight(), 1e-5}; }

TEST_CASE("Run-time GMR: every gmr entry, batch and allocation-free predict",
          "[runtime][reference][gmr]") {
  for (const auto& [key, entry] : test::statistics()["gmr"].as_object()) {
    const M m = M::parse(entry["manifold"].string());
    for (const json::Value& c : cases_in(entry).as_array()) {
      const Gmr<M> gmr(gmm_of(m, c["gmm"]), std::vector<int>{0}, tight_gmr());
      const json::Value& queries = c["queries"];
      Eigen::MatrixXd t(1, static_cast<Eigen::Index>(queries.size()));
      for (std::size_t q = 0; q < queries.size(); ++q) t(0, q) = queries.at(q)["t"].number();
      const std::vector<GmrResult<M>> batch = gmr.batch(t);
      Gmr<M>::Prediction p;
      Gmr<M>::Workspace work;
      for (std::size_t q = 0; q < queries.size(); ++q) {
        const json::Value& query = queries.at(q);
        INFO(query.path());
        const GmrResult<M>& r = batch[q];
        CHECK_THAT(dense(Eigen::Map<const Eigen::VectorXd>(r.responsibilities.data(),
                                                          r.responsibilities.size())),
                   IsNear(to_vector(query["h"]), kClosedFormTolerance));
        CHECK_THAT(dense(r.gaussian.mean()),
                   near_mean(gmr.output(), to_vector(query["tight"]["mu"]), kTightTolerance));
        CHECK_THAT(dense(r.gaussian.covariance()), IsNear(to_matrix(query["tight"]["sigma"]), kTightTolerance));
        CHECK_THAT(dense(r.gaussian.mean()),
                   near_mean(gmr.output(), to_vector(query["oracle"]["mu"]), kOracleTolerance));
        gmr.predict(t.col(q), p, work);  // reusing the previous query's buffers
        CHECK(gmr.output().project(p.mean) == r.gaussian.mean());  // as a Gaussian projects it
        CHECK(p.covariance == r.gaussian.covariance());
      }
    }
  }
}

TEST_CASE("Run-time task parameters and TP-GMM: the tp_transform and tpgmm_reproduction entries",
          "[runtime][reference][tpgmm]") {
  const json::Value& transform = test::statistics()["tp_transform_R1xS2"];
  const M m = M::parse("R1xS2");
  for (const json::Value& k : cases_in(transform).as_array()) {
    INFO(k.path());
    const TaskParameters<M> frame(m, to_matrix(k["A"]), to_vector(k["b"]));
    CHECK(gmm_difference(frame.to_global(gmm_of(m, k["gmm"])), gmm_of(m, k["result"])) <=
          kClosedFormTolerance);
  }
  for (const json::Value& k : cases_in(test::statistics()["tpgmm_reproduction_R1xS2"]).as_array()) {
    std::vector<Gmm<M>> local;
    std::vector<TaskParameters<M>> frames;
    for (const json::Value& f : k["frames"].as_array()) {
      local.push_back(gmm_of(m, f["gmm_local"]));
      frames.emplace_back(m, to_matrix(f["A"]), to_vector(f["b"]));
    }
    Eigen::MatrixXd t(1, static_cast<Eigen::Index>(k["steps"].size()));
    for (std::size_t s = 0; s < k["steps"].size(); ++s) t(0, s) = k["steps"].at(s)["t"].number();
    const TpGmm<M> model(local, std::vector<int>{0}, TpGmmOptions{tight_gmr(), tight(), true});
    const TpGmm<M>::Reproduction out = model.reproduce(frames, t);
    for (std::size_t j = 0; j < frames.size(); ++j)
      CHECK(gmm_difference(out.global_models[j], gmm_of(m, k["frames"].at(j)["gmm_global"])) <=
            kClosedFormTolerance);
    for (std::size_t s = 0; s < k["steps"].size(); ++s) {
      const json::Value& step = k["steps"].at(s);
      INFO(step.path());
      for (std::size_t j = 0; j < frames.size(); ++j)
        CHECK_THAT(dense(out.frame_gmr[j][s].gaussian.mean()),
                   IsNear(to_vector(step["tight"]["gmr_frame"].at(j)["mu"]), kTightTolerance));
      CHECK_THAT(dense(out.product[s].gaussian.mean()),
                 IsNear(to_vector(step["tight"]["product"]["mu"]), kTightTolerance));
      CHECK_THAT(dense(out.product[s].gaussian.covariance()),
                 IsNear(to_matrix(step["oracle"]["product"]["sigma"]), kOracleProductTolerance));
    }
  }
}

TEST_CASE("Run-time EM: the em_R1xS2 entry's initialisation, first step and trace",
          "[runtime][reference][em]") {
  const json::Value& e = test::statistics()["em_R1xS2"];
  const M m = M::parse("R1xS2");
  const GaussNewtonOptions reference_mle{1e-4, 100, true};  // the reference's |Delta|^2 < 1e-8
  for (const json::Value& cs : cases_in(e).as_array()) {
    INFO(cs.path());
    const Eigen::MatrixXd data = columns_of(cs["data"]);
    const TimeBasedOptions<M> init{Regularization::shrinkage(1e-3), TimeBins::ReferenceHalfOpen,
                                   reference_mle, m.origin()};
    const Gmm<M> initial = init_time_based(m, data, 0, e["K"].integer(), init);
    CHECK(gmm_difference(initial, gmm_of(m, cs["after_init_time_based"])) <= kClosedFormTolerance);
    EmOptions options;
    options.regularization = Regularization::shrinkage(1e-3);
    options.mle = reference_mle;
    EmOptions one = options;
    one.max_steps = 1;
    CHECK(gmm_difference(fit_em(data, initial, one).gmm, gmm_of(m, cs["after_1_em_step"])) <=
          kClosedFormTolerance);
    const EmFit<M> fit = fit_em(data, initial, options);
    CHECK(fit.report.converged());
    const std::vector<double> trace = cs["avg_neg_loglik_trace"].numbers();
    REQUIRE(fit.report.average_log_likelihood.size() == trace.size() + 1);
    for (std::size_t s = 0; s < trace.size(); ++s)
      CHECK(fit.report.average_log_likelihood[s] == Approx(-trace[s]).margin(1e-10));
  }
}

}  // namespace
}  // namespace riemlab
