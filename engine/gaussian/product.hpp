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
#include <vector>

#include "engine/gaussian/gauss_newton.hpp"

namespace riemlab {

template <class M>
struct ProductOptions {
  GaussNewtonOptions gauss_newton{};
  bool parallel_transport = true;
  std::optional<typename M::Point> initial;  // default: the first Gaussian's mean
};

// The true log-likelihood of the product at x, up to the constant: eq. (12) with each Gaussian's
// own normaliser, sum_p log N(x; mu_p, Sigma_p).
double product_log_likelihood(std::span<const Gaussian<Manifold>* const> factors,
                              ConstVectorRef x);
double product_log_likelihood(std::span<const Gaussian<Manifold>> factors, ConstVectorRef x);

// Every Gaussian must be on the same manifold (DimensionError otherwise); DataError for none.
Estimate<Manifold> product(std::span<const Gaussian<Manifold>* const> factors,
                           const ProductOptions<Manifold>& options = {});
Estimate<Manifold> product(std::span<const Gaussian<Manifold>> factors,
                           const ProductOptions<Manifold>& options = {});

}  // namespace riemlab
