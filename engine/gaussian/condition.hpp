// Gaussian conditioning on a product manifold (paper eqs. 16-18; Table II row 3), and marginals.
//
// The joint Gaussian lives on M = M_1 x ... x M_K; some factors are the input x_I (given), the
// others the output x_O. Gauss-Newton on x = (x_I, x_O) with x_I fixed:
//   eps = Log_x(mu),   Lambda|| = R Lambda R^T, R = transport mu -> x (eq. 18),   J = [0; -I],
//   Delta = Log_xO(mu_O) + (Lambda||_OO)^-1 Lambda||_OI Log_xI(mu_I),   x_O <- Exp_xO(Delta),
// and after convergence Sigma_O|I = (Lambda||_OO)^-1. Without transport (Lambda in place of
// Lambda||, as in previous work; Fig. 9; the input deviation still measured at mu_I) the
// conditioned means leave the geodesic, and the loop may not converge.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/linalg/cholesky.hpp"

namespace riemlab {

// A product split into input factors (some, not all, listed in increasing order) and the output
// (the others, in order), with the coordinates each takes in points and tangent vectors.
class FactorSplit {
 public:
  // Throws DimensionError naming the joint manifold and the bad list: empty, all factors, an
  // index out of range, repeated, or out of order.
  FactorSplit(const Manifold& joint, std::span<const int> input_factors);

  const Manifold& joint() const { return joint_; }
  const Manifold& input() const { return input_; }
  const Manifold& output() const { return output_; }
  const std::vector<int>& input_factors() const { return input_factors_; }
  const std::vector<int>& output_factors() const { return output_factors_; }
  // Coordinates of the joint's points / tangents that belong to the input and to the output, as
  // views (Eigen's indexed views copy their index objects: a std::vector would be copied, and
  // allocated, at every use).
  std::span<const int> input_point() const { return input_point_; }
  std::span<const int> output_point() const { return output_point_; }
  std::span<const int> input_tangent() const { return input_tangent_; }
  std::span<const int> output_tangent() const { return output_tangent_; }

 private:
  Manifold joint_, input_, output_;
  std::vector<int> input_factors_, output_factors_;
  std::vector<int> input_point_, output_point_, input_tangent_, output_tangent_;
};

// The marginal of the listed factors (distinct, in any order) of a Gaussian: their mean parts and
// the corresponding covariance block, on the sub-product Manifold::sub(factors).
Gaussian<Manifold> marginal(const Gaussian<Manifold>& joint, std::span<const int> factors);

struct ConditionOptions {
  GaussNewtonOptions gauss_newton{};
  bool parallel_transport = true;
};

template <class P, std::size_t... In>
class Conditioner;

// The conditional mean and covariance of one input, with the loop's report: what a conditioning
// computes before it is made a Gaussian (GMR uses it as is).
struct Conditional {
  Eigen::VectorXd mean;        // a point of the output
  Eigen::MatrixXd covariance;  // Sigma_O|I, in the tangent space at the mean
  ConvergenceReport report;
};

// Conditioning of one joint Gaussian on one split, prepared once for many inputs (GMR,
// trajectories).
template <>
class Conditioner<Manifold> {
 public:
  Conditioner(const Gaussian<Manifold>& joint, std::span<const int> input_factors,
              const ConditionOptions& options = {});

  const Gaussian<Manifold>& joint() const { return joint_; }
  const FactorSplit& split() const { return split_; }
  const Manifold& input() const { return split_.input(); }
  const Manifold& output() const { return split_.output(); }

  // The conditional N(x_O | x_I); `initial` starts the iteration elsewhere than mu_O (the
  // teaching mode steps through it one iteration at a time).
  Estimate<Manifold> operator()(ConstVectorRef x_in,
                                const std::optional<Eigen::VectorXd>& initial = {}) const;

  // Buffers of one conditioning, sized at the first call and reused by the next (no allocation).
  struct Workspace {
    Eigen::VectorXd x, next, point_in, point_out, eps, step, eps_in, delta;
    Eigen::MatrixXd r, scratch, lambda, lambda_oo, lambda_oi, sigma;
    Cholesky<Eigen::Dynamic> cholesky;
  };
  // The same into `out` with the buffers of `work`: x_in is checked, the initial estimate (a
  // point of the output, or null) too.
  void condition(ConstVectorRef x_in, const Eigen::VectorXd* initial, Workspace& work,
                 Conditional& out) const;

 private:
  void precision_at(const Eigen::VectorXd& at, Workspace& work) const;

  Gaussian<Manifold> joint_;
  FactorSplit split_;
  ConditionOptions options_;
};

// N(x_O | x_I) for the input factors of the joint Gaussian's manifold.
Estimate<Manifold> condition(const Gaussian<Manifold>& joint, std::span<const int> input_factors,
                             ConstVectorRef x_in, const ConditionOptions& options = {});

}  // namespace riemlab
