// Conditioning (eqs. 16-18; Table II row 3) and marginals on a product type known at compile
// time, the input factors In... given as template arguments: a typed front end of
// Conditioner<Manifold> (gaussian/condition.hpp).
#pragma once

#include <optional>

#include "engine/gaussian/condition.hpp"
#include "engine/manifold/product.hpp"
#include "engine/typed/gaussian.hpp"

namespace riemlab {

// The marginal of the factors Fs... of a Gaussian on a product: their mean parts and the
// corresponding covariance block.
template <std::size_t... Fs, class P>
Gaussian<SubProduct<P, Fs...>> marginal(const Gaussian<P>& joint) {
  return Gaussian<SubProduct<P, Fs...>>(
      riemlab::marginal(joint.runtime(), detail::runtime_factors<P>({Fs...})));
}

template <class P, std::size_t... In>
class Conditioner {
  static_assert(detail::strictly_increasing<In...>(), "input factors must be listed in order");
  static_assert(sizeof...(In) >= 1 && sizeof...(In) < P::kFactors,
                "inputs must be some, but not all, factors of the product");

 public:
  using Input = SubProduct<P, In...>;
  using Output = typename detail::SelectFactors<P, ComplementFactors<P, In...>>::type;

  explicit Conditioner(const Gaussian<P>& joint, const ConditionOptions& options = {})
      : joint_(joint), impl_(joint.runtime(), detail::runtime_factors<P>({In...}), options) {}

  const Gaussian<P>& joint() const { return joint_; }
  const Conditioner<riemlab::Manifold>& runtime() const { return impl_; }

  // The conditional N(x_O | x_I); `initial` starts the iteration elsewhere than mu_O.
  Estimate<Output> operator()(const typename Input::Point& x_in,
                              const std::optional<typename Output::Point>& initial = {}) const {
    std::optional<Eigen::VectorXd> start;
    if (initial) start = Eigen::VectorXd(*initial);
    return detail::typed<Output>(impl_(x_in, start));
  }

 private:
  Gaussian<P> joint_;
  Conditioner<riemlab::Manifold> impl_;
};

// N(x_O | x_I) for the input factors In... of the joint Gaussian's product manifold.
template <std::size_t... In, class P>
auto condition(const Gaussian<P>& joint, const typename SubProduct<P, In...>::Point& x_in,
               const ConditionOptions& options = {}) {
  return Conditioner<P, In...>(joint, options)(x_in);
}

}  // namespace riemlab
