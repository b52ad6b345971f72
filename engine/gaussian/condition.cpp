// Conditioning (eqs. 16-18), splits and marginals (condition.hpp).
#include "engine/gaussian/condition.hpp"

#include <string>

namespace riemlab {
namespace {

std::string listed(std::span<const int> factors) {
  std::string out = "[";
  for (std::size_t k = 0; k < factors.size(); ++k)
    out += (k ? ", " : "") + std::to_string(factors[k]);
  return out + "]";
}

// The coordinates factor i takes in a point (kind Point) or a tangent vector, appended to out.
void append_coordinates(const Manifold& m, int i, bool point, std::vector<int>& out) {
  const int begin = point ? m.point_offset(i) : m.tangent_offset(i);
  const int end = point ? m.point_offset(i + 1) : m.tangent_offset(i + 1);
  for (int k = begin; k < end; ++k) out.push_back(k);
}

std::vector<int> checked_inputs(const Manifold& joint, std::span<const int> inputs) {
  const std::string what = "a split of " + joint.name() + " with input factors " + listed(inputs);
  if (inputs.empty()) throw DimensionError(what + ": needs at least one input factor");
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    if (inputs[k] < 0 || inputs[k] >= joint.factor_count())
      throw DimensionError(what + ": there is no factor " + std::to_string(inputs[k]) +
                           " (factors 0 to " + std::to_string(joint.factor_count() - 1) + ")");
    for (std::size_t j = 0; j < k; ++j)
      if (inputs[j] == inputs[k])
        throw DimensionError(what + ": factor " + std::to_string(inputs[k]) + " is listed twice");
    if (k > 0 && inputs[k] < inputs[k - 1])
      throw DimensionError(what + ": list the input factors in increasing order");
  }
  if (static_cast<int>(inputs.size()) == joint.factor_count())
    throw DimensionError(what + ": every factor is an input, none is left to condition");
  return {inputs.begin(), inputs.end()};
}

std::vector<int> complement(const Manifold& joint, const std::vector<int>& inputs) {
  std::vector<int> out;
  for (int i = 0, k = 0; i < joint.factor_count(); ++i) {
    if (k < static_cast<int>(inputs.size()) && inputs[k] == i) {
      ++k;
      continue;
    }
    out.push_back(i);
  }
  return out;
}

}  // namespace

FactorSplit::FactorSplit(const Manifold& joint, std::span<const int> input_factors)
    : joint_(joint),
      input_(joint.sub(checked_inputs(joint, input_factors))),
      output_(joint.sub(complement(joint, checked_inputs(joint, input_factors)))),
      input_factors_(input_factors.begin(), input_factors.end()),
      output_factors_(complement(joint, input_factors_)) {
  for (int i : input_factors_) {
    append_coordinates(joint, i, true, input_point_);
    append_coordinates(joint, i, false, input_tangent_);
  }
  for (int i : output_factors_) {
    append_coordinates(joint, i, true, output_point_);
    append_coordinates(joint, i, false, output_tangent_);
  }
}

Gaussian<Manifold> marginal(const Gaussian<Manifold>& joint, std::span<const int> factors) {
  const Manifold& m = joint.manifold();
  const Manifold sub = m.sub(factors);
  std::vector<int> point, tangent;
  for (int i : factors) {
    append_coordinates(m, i, true, point);
    append_coordinates(m, i, false, tangent);
  }
  return Gaussian<Manifold>(sub, joint.mean()(point), joint.covariance()(tangent, tangent));
}

Conditioner<Manifold>::Conditioner(const Gaussian<Manifold>& joint,
                                   std::span<const int> input_factors,
                                   const ConditionOptions& options)
    : joint_(joint), split_(joint.manifold(), input_factors), options_(options) {
  detail::check_options(options.gauss_newton, "condition");
}

// Lambda|| = R Lambda R^T, R = transport mu -> x (eq. 18), into work.lambda. Without transport
// the output blocks of R are the identity (Lambda used as is for the output), while the input
// deviation is still measured at mu_I, as the reference does: Lambda_OI R_I^T Log_xI(mu_I) =
// -Lambda_OI Log_muI(x_I). For a Euclidean input (Fig. 9) R_I = I: this is plain Lambda.
void Conditioner<Manifold>::precision_at(const Eigen::VectorXd& at, Workspace& work) const {
  const int d = joint_.dim();
  work.r.resize(d, d);
  joint_.manifold().transport(joint_.mean(), at, work.r);
  if (!options_.parallel_transport)
    for (const int k : split_.output_tangent()) {
      work.r.row(k).setZero();
      work.r.col(k).setZero();
      work.r(k, k) = 1.0;
    }
  work.scratch.noalias() = work.r * joint_.precision();
  work.lambda.noalias() = work.scratch * work.r.transpose();
}

void Conditioner<Manifold>::condition(ConstVectorRef x_in, const Eigen::VectorXd* initial,
                                      Workspace& work, Conditional& out) const {
  constexpr std::string_view op = "condition";
  const Manifold& joint = joint_.manifold();
  const Manifold& input = split_.input();
  const Manifold& output = split_.output();
  input.check_point_size(x_in.size(), "condition: input x_I");
  input.check_point(x_in, "condition: input x_I");

  const std::span<const int> in_point = split_.input_point();
  const std::span<const int> out_point = split_.output_point();
  const std::span<const int> in_tangent = split_.input_tangent();
  const std::span<const int> out_tangent = split_.output_tangent();
  work.x = joint_.mean();
  work.point_in.resize(input.ambient_dim());
  input.project(x_in, work.point_in);
  work.x(in_point) = work.point_in;
  if (initial) {
    output.check_point_size(initial->size(), "condition: initial output estimate");
    output.check_point(*initial, "condition: initial output estimate");
    work.point_out.resize(output.ambient_dim());
    output.project(*initial, work.point_out);
    work.x(out_point) = work.point_out;
  }

  work.eps.resize(joint.dim());
  work.step.setZero(joint.dim());
  work.next.resize(joint.ambient_dim());
  out.report.reset();
  for (;;) {
    joint.log(work.x, joint_.mean(), work.eps);
    precision_at(work.x, work);
    work.lambda_oo = work.lambda(out_tangent, out_tangent);
    work.lambda_oi = work.lambda(out_tangent, in_tangent);
    work.eps_in = work.eps(in_tangent);
    work.delta.noalias() = work.lambda_oi * work.eps_in;
    work.cholesky.compute(work.lambda_oo);
    work.cholesky.solve_in_place(work.delta);
    work.delta = work.eps(out_tangent) + work.delta;
    work.step(out_tangent) = work.delta;
    joint.exp(work.x, work.step, work.next);  // moves the output factors only: Exp_g(0) = g
    work.x.swap(work.next);
    if (detail::record_step(out.report, work.delta.norm(), options_.gauss_newton, op)) break;
  }
  detail::finish(out.report, options_.gauss_newton, op);
  precision_at(work.x, work);
  work.lambda_oo = work.lambda(out_tangent, out_tangent);
  work.cholesky.compute(work.lambda_oo);
  work.cholesky.inverse_into(work.sigma);
  out.mean = work.x(out_point);
  out.covariance = 0.5 * (work.sigma + work.sigma.transpose());
}

Estimate<Manifold> Conditioner<Manifold>::operator()(
    ConstVectorRef x_in, const std::optional<Eigen::VectorXd>& initial) const {
  // The buffers of this thread's previous conditioning, reused (no allocation when the sizes
  // are the same).
  thread_local Workspace work;
  thread_local Conditional out;
  condition(x_in, initial ? &*initial : nullptr, work, out);
  return {Gaussian<Manifold>(split_.output(), out.mean, out.covariance), out.report};
}

Estimate<Manifold> condition(const Gaussian<Manifold>& joint, std::span<const int> input_factors,
                             ConstVectorRef x_in, const ConditionOptions& options) {
  return Conditioner<Manifold>(joint, input_factors, options)(x_in);
}

}  // namespace riemlab
