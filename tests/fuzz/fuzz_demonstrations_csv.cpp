// Fuzz target: a user's demonstrations CSV (engine/learn/demonstrations.hpp,
// docs/data-format.md), read as `riemlab fit` reads it, then a GMM fitted to what was read
// (K = 2, the time-based initialisation when factor 0 is R1, else k-means++; EM capped at 20
// steps to keep every input fast). Promises: a bad file is a csv::ParseError naming the line;
// the points read are on the manifold; a fit succeeds with a finite model or fails with an
// engine error that says why.
#include <string>

#include "engine/io/csv.hpp"
#include "engine/learn/demonstrations.hpp"
#include "engine/learn/fit.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input) {
  learn::DemonstrationSet demos{Manifold::sphere2(), {}, {}, ""};
  try {
    demos = learn::parse_demonstrations_csv(input, "fuzz.csv");
  } catch (const csv::ParseError& e) {
    if (std::string(e.what()).rfind("fuzz.csv:", 0) != 0)
      broken_promise(std::string("a CSV error that does not name the line: ") + e.what());
    return error_outcome(e.what());
  }
  const Eigen::MatrixXd x = demos.all_points();
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    try {
      demos.manifold.check_point(x.col(i), "a point read");
    } catch (const DomainError& e) {
      broken_promise(std::string("a point read is off the manifold: ") + e.what());
    }
  }
  const std::string read = "ok: " + std::to_string(demos.demos.size()) + " demonstrations, " +
                           std::to_string(x.cols()) + " samples on " + demos.manifold.key();
  learn::FitOptions options;
  options.k_min = options.k_max = 2;
  const Manifold& m = demos.manifold;
  options.init = m.factor(0).euclidean() && m.factor(0).dim() == 1 ? learn::Init::Time
                                                                   : learn::Init::KMeans;
  options.em.max_steps = 20;
  options.em.mle.max_iterations = 50;
  try {
    const learn::FitResult fit = learn::fit_gmm(m, x, options);
    for (const auto& c : fit.gmm.components())
      if (!c.mean().allFinite() || !c.covariance().allFinite())
        broken_promise("the GMM fitted is not finite");
  } catch (const Error& e) {
    return read + "; the fit: " + error_outcome(e.what());
  }
  return read + ", GMM fitted";
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_ENTRY_POINT
