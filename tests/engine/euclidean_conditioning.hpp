// On R^d Gaussian conditioning (eqs. 16-18) is the closed Gaussian form, with and without
// parallel transport (the identity there): the check for one product and split, which
// test_euclidean_conditioning.cpp (one input factor) and test_euclidean_conditioning_inputs.cpp
// (several) run, apart so that each file compiles in under 800 MB.
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <random>
#include <utility>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/engine/near.hpp"
#include "tests/support/random.hpp"

namespace riemlab::test::euclidean {

// The closed form: mu_O + S_OI S_II^-1 (x_I - mu_I) and S_OO - S_OI S_II^-1 S_IO, with `in` and
// `out` the tangent (= point) coordinates of the input and the output factors. (Not a template:
// compiled once, whatever the product.)
std::pair<Eigen::VectorXd, Eigen::MatrixXd> closed_form_conditional(const Eigen::VectorXd& mu,
                                                                    const Eigen::MatrixXd& s,
                                                                    const Eigen::VectorXd& x_i,
                                                                    const std::vector<int>& in,
                                                                    const std::vector<int>& out);

// Conditioner<P, In...> against the closed form on 50 random Gaussians and inputs.
template <class P, std::size_t... In>
void check_euclidean_conditioning(std::mt19937_64& rng, const std::vector<int>& in,
                                  const std::vector<int>& out) {
  using C = Conditioner<P, In...>;
  constexpr double kEuclideanTolerance = 1e-10;
  for (int k = 0; k < 50; ++k) {
    const Gaussian<P> joint = random_gaussian<P>(rng, 0.1, 2.0);
    const typename C::Input::Point x_in = random_point<typename C::Input>(rng);
    const auto [mean, cov] =
        closed_form_conditional(joint.mean(), joint.covariance(), x_in, in, out);
    for (const bool transport : {true, false}) {
      ConditionOptions options;
      options.parallel_transport = transport;
      const auto e = C(joint, options)(x_in);
      CHECK(e.report.iterations <= 2);
      CHECK_THAT(dense(e.gaussian.mean()), IsNear(mean, kEuclideanTolerance));
      CHECK_THAT(dense(e.gaussian.covariance()), IsNear(cov, kEuclideanTolerance));
    }
  }
}

}  // namespace riemlab::test::euclidean
