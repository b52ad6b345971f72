// Gaussian conditioning on a product manifold (paper eqs. 16-18; Table II row 3), and marginals.
//
// The joint Gaussian lives on M = M_1 x ... x M_K; the factors In... are the input x_I (given),
// the others the output x_O. Gauss-Newton on x = (x_I, x_O) with x_I fixed:
//   eps = Log_x(mu),   Lambda|| = R Lambda R^T, R = transport mu -> x (eq. 18),   J = [0; -I],
//   Delta = Log_xO(mu_O) + (Lambda||_OO)^-1 Lambda||_OI Log_xI(mu_I),   x_O <- Exp_xO(Delta),
// and after convergence Sigma_O|I = (Lambda||_OO)^-1. Without transport (Lambda in place of
// Lambda||, as in previous work; Fig. 9; the input deviation measured at mu_I, see precision_at)
// the conditioned means leave the geodesic, and the loop may not converge.
#pragma once

#include <optional>
#include <string>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/linalg/cholesky.hpp"
#include "engine/manifold/product.hpp"

namespace riemlab {

struct ConditionOptions {
  GaussNewtonOptions gauss_newton{};
  bool parallel_transport = true;
};

namespace detail {

template <class P, std::size_t... Fs>
struct FactorSet {
  using Manifold = SubProduct<P, Fs...>;
  static constexpr auto tangent = coordinates_of<P, Coordinates::Tangent, Fs...>();
  static constexpr auto point = coordinates_of<P, Coordinates::Point, Fs...>();

  static typename Manifold::Point take_point(const typename P::Point& x) {
    typename Manifold::Point out;
    for (std::size_t k = 0; k < point.size(); ++k) out[k] = x[point[k]];
    return out;
  }
  static void put_point(typename P::Point& x, const typename Manifold::Point& part) {
    for (std::size_t k = 0; k < point.size(); ++k) x[point[k]] = part[k];
  }
  template <class V>
  static Eigen::Matrix<double, Manifold::kDim, 1> take_tangent(const V& v) {
    Eigen::Matrix<double, Manifold::kDim, 1> out;
    for (std::size_t k = 0; k < tangent.size(); ++k) out[k] = v[tangent[k]];
    return out;
  }
};

template <class P, class A, class B>
Eigen::Matrix<double, A::Manifold::kDim, B::Manifold::kDim> take_block(
    const typename P::Matrix& m) {
  Eigen::Matrix<double, A::Manifold::kDim, B::Manifold::kDim> out;
  for (std::size_t i = 0; i < A::tangent.size(); ++i)
    for (std::size_t j = 0; j < B::tangent.size(); ++j) out(i, j) = m(A::tangent[i], B::tangent[j]);
  return out;
}

template <class P, class Seq>
struct FactorSetOf;
template <class P, std::size_t... Fs>
struct FactorSetOf<P, std::index_sequence<Fs...>> {
  using type = FactorSet<P, Fs...>;
};

}  // namespace detail

// The marginal of the factors Fs... of a Gaussian on a product: their mean parts and the
// corresponding covariance block.
template <std::size_t... Fs, class P>
Gaussian<SubProduct<P, Fs...>> marginal(const Gaussian<P>& joint) {
  using Set = detail::FactorSet<P, Fs...>;
  return Gaussian<typename Set::Manifold>(Set::take_point(joint.mean()),
                                          detail::take_block<P, Set, Set>(joint.covariance()));
}

// Conditioning of one joint Gaussian, prepared once for many inputs (GMR, trajectories).
template <class P, std::size_t... In>
class Conditioner {
  static_assert(detail::strictly_increasing<In...>(), "input factors must be listed in order");
  static_assert(sizeof...(In) >= 1 && sizeof...(In) < P::kFactors,
                "inputs must be some, but not all, factors of the product");

 public:
  using Inputs = detail::FactorSet<P, In...>;
  using Outputs = typename detail::FactorSetOf<P, ComplementFactors<P, In...>>::type;
  using Input = typename Inputs::Manifold;
  using Output = typename Outputs::Manifold;

  Conditioner(const Gaussian<P>& joint, const ConditionOptions& options = {})
      : joint_(joint), options_(options) {
    detail::check_options(options.gauss_newton, "condition");
  }

  const Gaussian<P>& joint() const { return joint_; }

  // The conditional N(x_O | x_I); `initial` starts the iteration elsewhere than mu_O (the
  // teaching mode steps through it one iteration at a time).
  Estimate<Output> operator()(const typename Input::Point& x_in,
                              const std::optional<typename Output::Point>& initial = {}) const;

 private:
  Gaussian<P> joint_;
  ConditionOptions options_;
};

// Outside the class, so that it is not inline: for the products declared in
// engine/instantiations/condition_extern.hpp it is compiled once, there.
template <class P, std::size_t... In>
auto Conditioner<P, In...>::operator()(const typename Input::Point& x_in,
                                       const std::optional<typename Output::Point>& initial) const
    -> Estimate<Output> {
  using OutMatrix = typename Output::Matrix;
  using OutTangent = typename Output::Tangent;
  constexpr std::string_view op = "condition";
  Input::check_point(x_in, "condition: input x_I");

  typename P::Point x = joint_.mean();
  Inputs::put_point(x, Input::project(x_in));
  if (initial) {
    Output::check_point(*initial, "condition: initial output estimate");
    Outputs::put_point(x, Output::project(*initial));
  }

  // Lambda|| = R Lambda R^T, R = transport mu -> x (eq. 18). Without transport the output
  // blocks of R are the identity (Lambda used as is for the output), while the input deviation
  // is still measured at mu_I, as the reference does: Lambda_OI R_I^T Log_xI(mu_I) =
  // -Lambda_OI Log_muI(x_I). For a Euclidean input (Fig. 9) R_I = I: this is plain Lambda.
  auto precision_at = [&](const typename P::Point& at) {
    typename P::Matrix r = P::transport(joint_.mean(), at);
    if (!options_.parallel_transport)
      for (const int k : Outputs::tangent) {
        r.row(k).setZero();
        r.col(k).setZero();
        r(k, k) = 1.0;
      }
    return typename P::Matrix(r * joint_.precision() * r.transpose());
  };

  ConvergenceReport report;
  for (;;) {
    const typename P::Tangent eps = P::log(x, joint_.mean());
    const typename P::Matrix lambda = precision_at(x);
    const OutMatrix lambda_oo = detail::take_block<P, Outputs, Outputs>(lambda);
    const auto lambda_oi = detail::take_block<P, Outputs, Inputs>(lambda);
    const OutTangent delta =
        Outputs::take_tangent(eps) +
        Cholesky<Output::kDim>(lambda_oo).solve(lambda_oi * Inputs::take_tangent(eps));
    typename P::Tangent step = P::Tangent::Zero();
    for (std::size_t k = 0; k < Outputs::tangent.size(); ++k) step[Outputs::tangent[k]] = delta[k];
    x = P::exp(x, step);  // moves the output factors only: Exp_g(0) = g on every factor
    if (detail::record_step(report, delta.norm(), options_.gauss_newton, op)) break;
  }
  detail::finish(report, options_.gauss_newton, op);
  const OutMatrix lambda_oo = detail::take_block<P, Outputs, Outputs>(precision_at(x));
  const OutMatrix sigma = Cholesky<Output::kDim>(lambda_oo).inverse();
  return {Gaussian<Output>(Outputs::take_point(x), 0.5 * (sigma + sigma.transpose())),
          std::move(report)};
}

// N(x_O | x_I) for the input factors In... of the joint Gaussian's product manifold.
template <std::size_t... In, class P>
auto condition(const Gaussian<P>& joint,
               const typename SubProduct<P, In...>::Point& x_in,
               const ConditionOptions& options = {}) {
  return Conditioner<P, In...>(joint, options)(x_in);
}

}  // namespace riemlab

#include "engine/instantiations/condition_extern.hpp"
