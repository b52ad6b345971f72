// Reading points, Gaussians and GMMs of the reference JSON ({priors, mus, sigmas}) for the tests.
#pragma once

#include <catch2/catch.hpp>
#include <vector>

#include "engine/riemlab.hpp"
#include "tests/support/reference.hpp"

namespace riemlab::test {

template <StaticManifold M>
std::vector<typename M::Point> points_of(const json::Value& rows) {
  const Eigen::MatrixXd m = to_matrix(rows);
  REQUIRE(m.cols() == M::kAmbientDim);
  std::vector<typename M::Point> out;
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(m.row(i).transpose());
  return out;
}

template <StaticManifold M>
Gmm<M> gmm_of(const json::Value& g) {
  const std::vector<typename M::Point> mus = points_of<M>(g["mus"]);
  REQUIRE(mus.size() == g["sigmas"].size());
  std::vector<Gaussian<M>> components;
  for (std::size_t k = 0; k < mus.size(); ++k)
    components.emplace_back(mus[k], mat<M::kDim>(g["sigmas"].at(k)));
  return Gmm<M>(g["priors"].numbers(), std::move(components));
}

// Largest entrywise difference of two GMMs' priors, means and covariances.
template <StaticManifold M>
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

}  // namespace riemlab::test
