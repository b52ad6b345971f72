// The product of Gaussians, eqs. (12)-(15) (product.hpp).
#include "engine/gaussian/product.hpp"

#include <string>

#include "engine/linalg/cholesky.hpp"

namespace riemlab {
namespace {

using Factors = std::span<const Gaussian<Manifold>* const>;

void check_same_manifold(Factors factors, std::string_view operation) {
  if (factors.empty()) throw DataError(std::string(operation) + ": no Gaussians to multiply");
  for (std::size_t p = 1; p < factors.size(); ++p)
    if (!(factors[p]->manifold() == factors[0]->manifold()))
      throw DimensionError(std::string(operation) + ": Gaussian " + std::to_string(p) + " is on " +
                           factors[p]->manifold().name() + ", Gaussian 0 on " +
                           factors[0]->manifold().name());
}

// Sum of the (transported) precisions at mu, and the precision-weighted sum of Log_mu(mu_p),
// into buffers sized once.
struct Accumulator {
  explicit Accumulator(int d) : r(d, d), scratch(d, d), lambda(d, d), lambda_sum(d, d),
                                v(d), weighted(d) {}
  Eigen::MatrixXd r, scratch, lambda, lambda_sum;
  Eigen::VectorXd v, weighted;

  void run(Factors factors, const Eigen::VectorXd& at, bool parallel_transport) {
    lambda_sum.setZero();
    weighted.setZero();
    for (const Gaussian<Manifold>* p : factors) {
      const Gaussian<Manifold>& g = *p;
      const Manifold& m = g.manifold();
      if (parallel_transport) {
        m.transport(g.mean(), at, r);
        scratch.noalias() = r * g.precision();
        lambda.noalias() = scratch * r.transpose();
      } else {
        lambda = g.precision();
      }
      lambda_sum += lambda;
      m.log(at, g.mean(), v);
      weighted.noalias() += lambda * v;
    }
  }
};


std::vector<const Gaussian<Manifold>*> pointers(std::span<const Gaussian<Manifold>> factors) {
  std::vector<const Gaussian<Manifold>*> out;
  for (const Gaussian<Manifold>& g : factors) out.push_back(&g);
  return out;
}

}  // namespace

double product_log_likelihood(Factors factors, ConstVectorRef x) {
  check_same_manifold(factors, "product_log_likelihood");
  double sum = 0.0;
  for (const Gaussian<Manifold>* g : factors) sum += g->log_density(x);
  return sum;
}

double product_log_likelihood(std::span<const Gaussian<Manifold>> factors, ConstVectorRef x) {
  return product_log_likelihood(pointers(factors), x);
}

Estimate<Manifold> product(std::span<const Gaussian<Manifold>> factors,
                           const ProductOptions<Manifold>& options) {
  return product(pointers(factors), options);
}

Estimate<Manifold> product(Factors factors, const ProductOptions<Manifold>& options) {
  constexpr std::string_view op = "product";
  detail::check_options(options.gauss_newton, op);
  check_same_manifold(factors, op);
  const Manifold& m = factors[0]->manifold();

  Eigen::VectorXd mu = factors[0]->mean();
  if (options.initial) {
    m.check_point_size(options.initial->size(), "product: initial estimate");
    m.check_point(*options.initial, "product: initial estimate");
    mu = m.project(*options.initial);
  }

  Accumulator sums(m.dim());
  Cholesky<Eigen::Dynamic> cholesky;
  Eigen::VectorXd next(m.ambient_dim());
  ConvergenceReport report;
  for (;;) {
    sums.run(factors, mu, options.parallel_transport);
    cholesky.compute(sums.lambda_sum);
    cholesky.solve_in_place(sums.weighted);  // Delta
    m.exp(mu, sums.weighted, next);
    mu.swap(next);
    if (detail::record_step(report, sums.weighted.norm(), options.gauss_newton, op)) break;
  }
  detail::finish(report, options.gauss_newton, op);
  sums.run(factors, mu, options.parallel_transport);
  cholesky.compute(sums.lambda_sum);
  Eigen::MatrixXd sigma;
  cholesky.inverse_into(sigma);
  return {Gaussian<Manifold>(m, mu, 0.5 * (sigma + sigma.transpose())), std::move(report)};
}

}  // namespace riemlab
