// GMR (eqs. 19-25) on a product type known at compile time, the input factors In... as template
// arguments: a typed front end of Gmr<Manifold> (mixture/gmr.hpp).
#pragma once

#include <span>
#include <vector>

#include "engine/mixture/gmr.hpp"
#include "engine/typed/condition.hpp"
#include "engine/typed/gmm.hpp"

namespace riemlab {

namespace detail {
template <class Out>
GmrResult<Out> typed(GmrResult<riemlab::Manifold>&& r) {
  return {Gaussian<Out>(std::move(r.gaussian)), std::move(r.responsibilities),
          std::move(r.mean_report)};
}
}  // namespace detail

template <class P, std::size_t... In>
class Gmr {
 public:
  using ComponentConditioner = Conditioner<P, In...>;
  using Input = typename ComponentConditioner::Input;
  using Output = typename ComponentConditioner::Output;
  using InputPoint = typename Input::Point;
  using OutputPoint = typename Output::Point;

  explicit Gmr(const Gmm<P>& gmm, const GmrOptions& options = {})
      : impl_(gmm.runtime(), detail::runtime_factors<P>({In...}), options) {}

  std::size_t size() const { return impl_.size(); }
  const Gmr<riemlab::Manifold>& runtime() const { return impl_; }

  // h_i(x_I), eq. (21) with the priors, by log-sum-exp.
  std::vector<double> responsibilities(const InputPoint& x_in) const {
    return impl_.responsibilities(x_in);
  }

  // P(x_O | x_I) ~ N(mu_O, Sigma_O), eqs. (19)-(25).
  GmrResult<Output> operator()(const InputPoint& x_in) const {
    return detail::typed<Output>(impl_(ConstVectorRef(x_in)));
  }

  // Many queries at once (a time-driven trajectory): one result per input, in order.
  std::vector<GmrResult<Output>> operator()(std::span<const InputPoint> inputs) const {
    std::vector<GmrResult<riemlab::Manifold>> r = impl_.batch(columns<Input>(inputs));
    std::vector<GmrResult<Output>> out;
    out.reserve(r.size());
    for (auto& x : r) out.push_back(detail::typed<Output>(std::move(x)));
    return out;
  }
  std::vector<GmrResult<Output>> operator()(const std::vector<InputPoint>& inputs) const {
    return (*this)(std::span<const InputPoint>(inputs));
  }

 private:
  Gmr<riemlab::Manifold> impl_;
};

}  // namespace riemlab
