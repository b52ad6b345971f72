// Fitting, the model and frames files, and reproducing (engine/learn/): a model saved and loaded
// is the same bit for bit, BIC picks the K it should, a bad file names the member at fault, and
// the reproduction is the engine's GMR or TP-GMM at each input.
#include <catch2/catch.hpp>

#include <string>

#include "engine/learn/fit.hpp"
#include "engine/learn/frames_file.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/learn/reach_generator.hpp"
#include "engine/learn/reproduce.hpp"
#include "engine/mixture/tpgmm.hpp"
#include "tests/engine/near.hpp"

namespace riemlab::learn {
namespace {

using Catch::Matchers::Contains;

const Reach& reach() {
  static const Reach r = make_reach();
  return r;
}

FitOptions options(int k_min, int k_max) {
  FitOptions o;
  o.k_min = k_min;
  o.k_max = k_max;
  o.em.regularization = Regularization::min_eigenvalue(1e-3);
  return o;
}

const Model& fitted() {
  static const Model m = [] {
    const FitResult f = fit_gmm(reach().demos.manifold, reach().demos.all_points(), options(2, 4));
    Model model{{f.gmm}, false, {}};
    model.info.em = f.report;
    model.info.init = "time";
    model.info.regularization = Regularization::min_eigenvalue(1e-3);
    for (const KScore& s : f.scores) model.info.bic.emplace_back(s.k, s.bic);
    model.info.data_file = "reach.csv";
    return model;
  }();
  return m;
}

void check_same(const Gmm<Manifold>& a, const Gmm<Manifold>& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.manifold() == b.manifold());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a.prior(k) == b.prior(k));
    CHECK(a.component(k).mean() == b.component(k).mean());
    CHECK(a.component(k).covariance() == b.component(k).covariance());
  }
}

TEST_CASE("Fit: BIC is -2 N L + p ln N, and the kept K has the lowest", "[learn][fit]") {
  CHECK(free_parameters(3, 7) == 2 + 3 * (7 + 28));
  CHECK(bic(1.5, 100, 3, 7) == Approx(-300.0 + 107 * std::log(100.0)));
  const FitResult f = fit_gmm(reach().demos.manifold, reach().demos.all_points(), options(2, 4));
  REQUIRE(f.scores.size() == 3);
  double lowest = f.scores.front().bic;
  int best = f.scores.front().k;
  for (const KScore& s : f.scores) {
    CHECK(s.bic == Approx(bic(s.average_log_likelihood, reach().demos.samples(), s.k, 7)));
    if (s.bic < lowest) lowest = s.bic, best = s.k;
  }
  CHECK(static_cast<int>(f.gmm.size()) == best);
  // The progress callback sees every EM step of every K.
  int calls = 0;
  fit_gmm(reach().demos.manifold, reach().demos.all_points(), options(2, 2),
          [&](int k, int, double) {
            CHECK(k == 2);
            ++calls;
          });
  CHECK(calls >= 2);
}

TEST_CASE("Fit: what cannot be fitted is refused before EM", "[learn][fit]") {
  const Manifold m = reach().demos.manifold;
  CHECK_RAISES(fit_gmm(m, reach().demos.all_points().leftCols(3), options(4, 4)), DataError,
               Contains("3 samples for 4 components"));
  FitOptions o = options(2, 2);
  o.time_factor = 1;
  CHECK_RAISES(fit_gmm(m, reach().demos.all_points(), o), DataError,
               Contains("factor 1 of R1xR3xS3 is R3") && Contains("kmeans++"));
  CHECK_RAISES(fit_gmm(m, reach().demos.all_points(), options(3, 2)), Error, Contains("KMIN:KMAX"));
  o = options(2, 2);
  o.init = Init::KMeans;
  CHECK(fit_gmm(m, reach().demos.all_points(), o).gmm.size() == 2);
}

TEST_CASE("Model file: written and read back, bit for bit, with its report", "[learn][model]") {
  const Model& model = fitted();
  const std::string text = json::dump(to_json(model));
  const Model back = model_from_json(json::parse(text, "model.json"));
  check_same(back.gmm(), model.gmm());
  CHECK(back.info.em->average_log_likelihood == model.info.em->average_log_likelihood);
  CHECK(back.info.bic == model.info.bic);
  CHECK(back.info.regularization->lambda == 1e-3);
  CHECK(json::dump(to_json(back)) == text);  // a second round changes nothing
  // A TP-GMM: one GMM per frame.
  const Model tp{{model.gmm(), model.gmm()}, true, {}};
  const Model tp_back = model_from_json(json::parse(json::dump(to_json(tp)), "tp.json"));
  CHECK(tp_back.task_parameterized);
  REQUIRE(tp_back.frames.size() == 2);
  check_same(tp_back.frames[1], model.gmm());
}

TEST_CASE("Model file: a bad one is an error naming the member", "[learn][model]") {
  const auto edited = [](const std::string& from, const std::string& to) {
    std::string text = json::dump(to_json(fitted()));
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    return json::parse(text, "m.json");
  };
  CHECK_RAISES(model_from_json(edited("\"riemlab-gmm\"", "\"riemlab-scene\"")), json::TypeError,
               Contains("format") && Contains("not a riemlab model"));
  CHECK_RAISES(model_from_json(edited("\"version\": 1", "\"version\": 2")), json::TypeError,
               Contains("version") && Contains("reads version 1"));
  CHECK_RAISES(model_from_json(edited("\"R1xR3xS3\"", "\"R1xQ3\"")), json::TypeError,
               Contains("manifold") && Contains("unknown factor 'Q3'"));
  CHECK_RAISES(model_from_json(edited("\"R1xR3xS3\"", "\"R1xR3\"")), json::TypeError,
               Contains("means[0]") && Contains("4 numbers"));
  // A covariance that is not positive definite, placed at its mean's member.
  json::Value v = to_json(fitted());
  v["covariances"].at(0).at(0).at(0) = -1.0;
  CHECK_RAISES(model_from_json(v), json::TypeError,
               Contains("means[0]") && Contains("not positive definite"));
  json::Value priors = to_json(fitted());
  priors["priors"].at(0) = 5.0;
  CHECK_RAISES(model_from_json(priors), json::TypeError, Contains("priors") && Contains("sum to"));
  CHECK_RAISES(read_model("/no/such/model.json"), Error, Contains("/no/such/model.json"));
}

TEST_CASE("Frames files: read back as written, a missing or extra demonstration named",
          "[learn][frames]") {
  const json::Value v = demonstration_frames_json(reach().demos, reach().frames);
  const DemonstrationFrames back =
      demonstration_frames_from_json(json::parse(json::dump(v), "f.json"), reach().demos);
  REQUIRE(back.size() == reach().frames.size());
  CHECK(back[3][1].a() == reach().frames[3][1].a());
  CHECK(back[3][1].b() == reach().frames[3][1].b());
  DemonstrationSet fewer = reach().demos;
  fewer.demos.pop_back();
  CHECK_RAISES(demonstration_frames_from_json(v, fewer), json::TypeError,
               Contains("demonstration 'd8' is not in"));
  DemonstrationSet renamed = reach().demos;
  renamed.demos[0].label = "other";
  CHECK_RAISES(demonstration_frames_from_json(v, renamed), json::TypeError,
               Contains("no frames for demonstration 'other'"));
  const json::Value one = frames_json(reach().frames[0]);
  CHECK(frames_from_json(one, reach().demos.manifold).size() == 2);
  CHECK_RAISES(frames_from_json(one, Manifold::parse("R1xS2")), json::TypeError,
               Contains("the frames are on R1xR3xS3"));
}

TEST_CASE("Reproduce: a GMM's is GMR at each input, a TP-GMM's the engine's TP-GMM",
          "[learn][reproduce]") {
  const Model& model = fitted();
  Eigen::MatrixXd t(1, 5);
  t << 0.0, 0.25, 0.5, 0.75, 1.0;
  const int inputs[] = {0};
  const Reproduction r = reproduce(model, inputs, t);
  const Gmr<Manifold> gmr(model.gmm(), inputs);
  for (Eigen::Index s = 0; s < t.cols(); ++s) {
    const GmrResult<Manifold> g = gmr(t.col(s));
    CHECK(r.means.col(s) == g.gaussian.mean());
    CHECK(r.covariances[s] == g.gaussian.covariance());
  }
  // The error against the reproduction's own means is zero; against a shifted copy, the shift.
  CHECK(reproduction_error(r, r.means)[0].max == 0.0);
  Eigen::MatrixXd shifted = r.means;
  shifted.row(0).array() += 0.01;
  const std::vector<FactorError> e = reproduction_error(r, shifted);
  CHECK(e[0].factor == "R3 (factor 1)");
  CHECK(e[0].rms == Approx(0.01).epsilon(1e-9));
  CHECK(e[1].rms < 1e-12);  // S3: the distance of a point to itself, to rounding
  CHECK(reproduction_csv(r).find("in_0,mean_0,") == 0);
  CHECK(reproduction_json(r)["steps"].size() == 5);

  const std::vector<FitResult> f = fit_tpgmm(reach().demos, reach().frames, options(3, 3));
  const Model tp{{f[0].gmm, f[1].gmm}, true, {}};
  const Reproduction rt = reproduce(tp, inputs, t, reach().frames[2]);
  const TpGmm<Manifold> engine({f[0].gmm, f[1].gmm}, inputs,
                               TpGmmOptions{{}, GaussNewtonOptions{1e-10, 1000, false}, true});
  const auto direct = engine.reproduce(reach().frames[2], t);
  for (Eigen::Index s = 0; s < t.cols(); ++s)
    CHECK(rt.means.col(s) == direct.product[s].gaussian.mean());
  // In-sample, the TP-GMM starts and ends near the demonstration's own ends.
  const Eigen::MatrixXd& demo = reach().demos.demos[2].points;
  CHECK((rt.means.col(0).head(3) - demo.col(0).segment(1, 3)).norm() < 0.05);
  CHECK((rt.means.col(4).head(3) - demo.col(demo.cols() - 1).segment(1, 3)).norm() < 0.05);
  CHECK_RAISES(reproduce(tp, inputs, t), DataError, Contains("new situation gives 0"));
  CHECK_RAISES(reproduce(model, inputs, t, reach().frames[2]), DataError,
               Contains("frames are for a task-parameterized model"));
  CHECK_RAISES(reproduce(model, inputs, Eigen::MatrixXd::Zero(2, 3)), DimensionError,
               Contains("has 1 coordinates, got 2"));
}

}  // namespace
}  // namespace riemlab::learn
