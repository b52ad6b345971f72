// The stationary points of Fig. 3's product (product_stationary.hpp): the Hessian of eq. (12), a
// gradient ascent on it, and the Gauss-Newton iterates of the product.
#include "scenes/figures/product_stationary.hpp"

#include <algorithm>

#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::figures::detail {
namespace {

using Vec3 = Eigen::Vector3d;

}  // namespace

Eigen::Vector2d hessian_eigenvalues(const std::vector<Gaussian<S2>>& gs, const Vec3& x) {
  const double h = 1e-4;
  auto f = [&](double a, double b) {
    return product_log_likelihood<S2>(gs, S2::exp(x, Eigen::Vector2d(a, b)));
  };
  Eigen::Matrix2d hess;
  const double f0 = f(0, 0);
  hess(0, 0) = (f(h, 0) - 2 * f0 + f(-h, 0)) / (h * h);
  hess(1, 1) = (f(0, h) - 2 * f0 + f(0, -h)) / (h * h);
  hess(0, 1) = hess(1, 0) = (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4 * h * h);
  return symmetric_eigen<2>(hess).values;
}

std::string stationary_kind(const Eigen::Vector2d& eigenvalues) {
  if (eigenvalues.maxCoeff() < 0) return "mode";
  if (eigenvalues.minCoeff() > 0) return "minimum";
  return "saddle";
}

// The Gauss-Newton iterates of the product from `start`: each step of the loop depends only on
// the current estimate, so running one iteration at a time from the last iterate retraces it.
std::vector<Vec3> gauss_newton_path(const std::vector<Gaussian<S2>>& gs, const Vec3& start,
                                    const GaussNewtonOptions& gn) {
  std::vector<Vec3> path{start};
  ProductOptions<S2> one;
  one.gauss_newton.max_iterations = 1;
  one.gauss_newton.throw_if_not_converged = false;
  for (int i = 0; i < gn.max_iterations; ++i) {
    one.initial = path.back();
    const Estimate<S2> e = product<S2>(gs, one);
    path.push_back(e.gaussian.mean());
    if (e.report.final_step < gn.tolerance) break;
  }
  return path;
}

// A local maximum of the true log-likelihood (eq. 12) from `start`, by gradient ascent on the
// sphere (central differences in T_x, a step halved until L increases): what the modes of the true
// heatmap are, found without the product's Gauss-Newton.
Vec3 ascend_true_log_likelihood(const std::vector<Gaussian<S2>>& gs, Vec3 x) {
  const auto f = [&](const Vec3& y) { return product_log_likelihood<S2>(gs, y); };
  double step = 0.05;
  // At most 2000 steps: the shipped Fig. 3b's ascents end (|gradient| < 1e-8) within 300; an
  // ill-conditioned configuration (a covariance of 5.5 beside one of 0.04) zigzagged for 20,000.
  for (int i = 0; i < 2000 && step > 1e-14; ++i) {
    const double h = 1e-6;
    const Eigen::Vector2d g((f(S2::exp(x, Eigen::Vector2d(h, 0))) - f(S2::exp(x, Eigen::Vector2d(-h, 0)))) / (2 * h),
                            (f(S2::exp(x, Eigen::Vector2d(0, h))) - f(S2::exp(x, Eigen::Vector2d(0, -h)))) / (2 * h));
    if (g.norm() < 1e-8) break;
    const Vec3 y = S2::exp(x, step * g / std::max(1.0, g.norm()));
    if (f(y) > f(x)) {
      x = y;
      step = std::min(0.2, 1.5 * step);
    } else {
      step *= 0.5;
    }
  }
  return x;
}

}  // namespace riemlab::figures::detail
