// What the tests of tests/reference/statistics.json share: the tolerances its entries imply
// and the readers of its cases.
//   Log_mu(x) 1e-12 (a closed-form map), log-density 1e-10 (a sum of a few rounded terms),
//   "tight" results 1e-8: the reference ran Gauss-Newton to |Delta| < 1e-12 and so do we here; two
//     such fixed points agree far better than 1e-8, the margin absorbs the conditioning of the
//     estimate (a covariance from 30 points amplifies the rounding of each Log by ~10),
//   "oracle" results 1e-3: they come from the reference library's own loop, stopped early at a
//     loose threshold (docs/conventions.md); they differ from "tight" by up to ~1e-4.
// S^3 means are compared up to sign (q and -q are the same rotation); maps are not.
#pragma once

#include <catch2/catch.hpp>

#include <type_traits>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/reference.hpp"

namespace riemlab::test::stats {

// What the tests use of tests/engine/near.hpp and tests/support/reference.hpp, so that
// `using namespace test::stats;` is all a test file needs.
using test::dense;
using test::IsNear;
using test::IsNearUpToSign;
using test::mat;
using test::vec;

constexpr double kMapTolerance = 1e-12;
constexpr double kLogDensityTolerance = 1e-10;
constexpr double kTightTolerance = 1e-8;
constexpr double kOracleTolerance = 1e-3;
constexpr double kTightGaussNewtonTolerance = 1e-12;  // statistics.json: tight_tolerance_norm_delta

// A mean on M compared with the reference: up to sign when M is S^3.
template <StaticManifold M>
test::NearMatcher IsNearMean(const typename M::Point& expected, double tolerance) {
  if constexpr (std::is_same_v<M, S3>) return IsNearUpToSign(expected, tolerance);
  return IsNear(expected, tolerance);
}

template <StaticManifold M>
std::vector<typename M::Point> points_of(const json::Value& rows) {
  const Eigen::MatrixXd m = test::to_matrix(rows);
  REQUIRE(m.cols() == M::kAmbientDim);
  std::vector<typename M::Point> out;
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(m.row(i).transpose());
  return out;
}

template <StaticManifold M>
std::vector<Gaussian<M>> gaussians_of(const json::Value& c) {
  const std::vector<typename M::Point> mus = points_of<M>(c["mus"]);
  REQUIRE(mus.size() == c["sigmas"].size());
  std::vector<Gaussian<M>> out;
  for (std::size_t p = 0; p < mus.size(); ++p)
    out.emplace_back(mus[p], mat<M::kDim>(c["sigmas"].at(p)));
  return out;
}

inline const json::Value& cases_of(const json::Value& entry) {
  const json::Value& cases = entry["cases"];
  REQUIRE(cases.size() > 0);  // an empty list would make the test pass vacuously
  return cases;
}

inline GaussNewtonOptions tight_options() {
  GaussNewtonOptions o;
  o.tolerance = kTightGaussNewtonTolerance;
  o.max_iterations = 1000;
  return o;
}

}  // namespace riemlab::test::stats
