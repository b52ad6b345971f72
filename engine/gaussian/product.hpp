// The product of P Riemannian Gaussians, approximated by one Gaussian (paper eqs. 12-15;
// Table II row 2).
//
// The true log-likelihood of the product is L(x) = c + sum_p -1/2 Log_mu_p(x)^T Sigma_p^-1
// Log_mu_p(x) (eq. 12). Gauss-Newton maximises it jointly over all P Gaussians:
//   eps_p = Log_mu~(mu_p),   Lambda||_p = R_p Sigma_p^-1 R_p^T,   R_p = transport mu_p -> mu~,
//   Delta = (sum_p Lambda||_p)^-1 sum_p Lambda||_p eps_p,   mu~ <- Exp_mu~(Delta),
// with every R_p recomputed at every iteration (it depends on the moving mu~), and after
// convergence Sigma~ = (sum_p Lambda||_p)^-1. Without parallel transport (R_p = I) is offered for
// comparison only; it can fail to converge.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/linalg/cholesky.hpp"

namespace riemlab {

template <Manifold M>
struct ProductOptions {
  GaussNewtonOptions gauss_newton{};
  bool parallel_transport = true;
  std::optional<typename M::Point> initial;  // default: the first Gaussian's mean
};

// The true log-likelihood of the product at x, up to the constant: eq. (12) with each Gaussian's
// own normaliser, sum_p log N(x; mu_p, Sigma_p).
template <Manifold M>
double product_log_likelihood(std::span<const Gaussian<M>> factors, const typename M::Point& x) {
  double sum = 0.0;
  for (const Gaussian<M>& g : factors) sum += g.log_density(x);
  return sum;
}

template <Manifold M>
Estimate<M> product(std::span<const Gaussian<M>> factors, const ProductOptions<M>& options = {}) {
  using Point = typename M::Point;
  using Tangent = typename M::Tangent;
  using Matrix = typename M::Matrix;
  constexpr std::string_view op = "product";
  detail::check_options(options.gauss_newton, op);
  if (factors.empty()) throw DataError("product: no Gaussians to multiply");

  Point mu = factors[0].mean();
  if (options.initial) {
    M::check_point(*options.initial, "product: initial estimate");
    mu = M::project(*options.initial);
  }

  // Sum of the (transported) precisions at mu, and the precision-weighted sum of Log_mu(mu_p).
  auto accumulate = [&](const Point& at, Matrix& lambda_sum, Tangent& weighted) {
    lambda_sum.setZero();
    weighted.setZero();
    for (const Gaussian<M>& g : factors) {
      Matrix lambda = g.precision();
      if (options.parallel_transport) {
        const Matrix r = M::transport(g.mean(), at);
        lambda = r * lambda * r.transpose();
      }
      lambda_sum += lambda;
      weighted += lambda * M::log(at, g.mean());
    }
  };

  ConvergenceReport report;
  Matrix lambda_sum;
  Tangent weighted;
  for (;;) {
    accumulate(mu, lambda_sum, weighted);
    const Tangent delta = Cholesky<M::kDim>(lambda_sum).solve(weighted);
    mu = M::exp(mu, delta);
    if (detail::record_step(report, delta.norm(), options.gauss_newton, op)) break;
  }
  detail::finish(report, options.gauss_newton, op);
  accumulate(mu, lambda_sum, weighted);
  const Matrix sigma = Cholesky<M::kDim>(lambda_sum).inverse();
  return {Gaussian<M>(mu, 0.5 * (sigma + sigma.transpose())), std::move(report)};
}

template <Manifold M>
Estimate<M> product(const std::vector<Gaussian<M>>& factors,
                    const ProductOptions<M>& options = {}) {
  return product<M>(std::span<const Gaussian<M>>(factors), options);
}

}  // namespace riemlab

#include "engine/instantiations/product_extern.hpp"
