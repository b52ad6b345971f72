// On R^d Gaussian conditioning (eqs. 16-18) is the closed Gaussian form, with and without
// parallel transport, given several factors (one factor: test_euclidean_conditioning.cpp). The
// closed form, closed_form_conditional (euclidean_conditioning.hpp), is compiled here.
#include <catch2/catch.hpp>

#include <random>
#include <utility>
#include <vector>

#include "engine/linalg/symmetric_eigen.hpp"
#include "tests/engine/euclidean_conditioning.hpp"

namespace riemlab {
namespace {

using namespace test::euclidean;

TEST_CASE("On R^d conditioning is the closed Gaussian form, given several factors",
          "[paper][euclidean][conditioning]") {
  std::mt19937_64 rng(20170113);  // as every section of the one-factor case
  SECTION("R2 x R1 x R3, given the R2 and R3 factors") {
    check_euclidean_conditioning<Product<R2, R1, R3>, 0, 2>(rng, {0, 1, 3, 4, 5}, {2});
  }
}

}  // namespace

namespace test::euclidean {

std::pair<Eigen::VectorXd, Eigen::MatrixXd> closed_form_conditional(const Eigen::VectorXd& mu,
                                                                    const Eigen::MatrixXd& s,
                                                                    const Eigen::VectorXd& x_i,
                                                                    const std::vector<int>& in,
                                                                    const std::vector<int>& out) {
  const auto n_in = static_cast<Eigen::Index>(in.size());
  const auto n_out = static_cast<Eigen::Index>(out.size());
  Eigen::VectorXd mu_i(n_in), mu_o(n_out);
  Eigen::MatrixXd s_ii(n_in, n_in), s_oi(n_out, n_in), s_oo(n_out, n_out);
  for (Eigen::Index a = 0; a < n_out; ++a) {
    mu_o[a] = mu[out[a]];
    for (Eigen::Index b = 0; b < n_out; ++b) s_oo(a, b) = s(out[a], out[b]);
    for (Eigen::Index b = 0; b < n_in; ++b) s_oi(a, b) = s(out[a], in[b]);
  }
  for (Eigen::Index a = 0; a < n_in; ++a) {
    mu_i[a] = mu[in[a]];
    for (Eigen::Index b = 0; b < n_in; ++b) s_ii(a, b) = s(in[a], in[b]);
  }
  // S_II^-1 from its eigen decomposition: independent of the engine's Cholesky, and cheaper to
  // compile than an Eigen factorisation at dynamic size (symmetric_eigen is compiled once).
  const SymmetricEigen<Eigen::Dynamic> e = symmetric_eigen<Eigen::Dynamic>(s_ii);
  const Eigen::MatrixXd s_ii_inverse =
      e.vectors * e.values.cwiseInverse().asDiagonal() * e.vectors.transpose();
  return {mu_o + s_oi * (s_ii_inverse * (x_i - mu_i)),
          s_oo - s_oi * s_ii_inverse * s_oi.transpose()};
}

}  // namespace test::euclidean
}  // namespace riemlab
