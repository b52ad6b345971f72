// Task-parameterized GMM on a product manifold (paper Sec. III-D and IV).
//
// The skill is encoded by one GMM per frame of reference, each learnt from the demonstrations
// expressed in that frame (local data). To reproduce it in a new situation:
//   1. each frame's GMM is moved to the global frame by that frame's new task parameters (A, b),
//      component by component (eqs. 26-27);
//   2. at each input (time step), GMR in every frame gives P_j(x_O | x_I) (eqs. 19-25);
//   3. the frames' Gaussians are multiplied jointly (eqs. 12-15) into the reproduction.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/product.hpp"
#include "engine/mixture/gmm.hpp"
#include "engine/mixture/gmr.hpp"
#include "engine/mixture/task_parameters.hpp"

namespace riemlab {

struct TpGmmOptions {
  GmrOptions gmr{};                 // GMR in every frame
  GaussNewtonOptions product{};     // the product of the frames' Gaussians
  bool product_parallel_transport = true;
};

template <class P, std::size_t... In>
class TpGmm {
 public:
  using Regression = Gmr<P, In...>;
  using Input = typename Regression::Input;
  using Output = typename Regression::Output;
  using InputPoint = typename Input::Point;

  struct Reproduction {
    std::vector<Gmm<P>> global_models;                      // [frame]: the moved GMMs (26-27)
    std::vector<std::vector<GmrResult<Output>>> frame_gmr;  // [frame][step]: GMR in each frame
    std::vector<Estimate<Output>> product;                  // [step]: the product of the frames
  };

  // One GMM per frame, each in its frame's local coordinates.
  explicit TpGmm(std::vector<Gmm<P>> local_models, const TpGmmOptions& options = {})
      : local_(std::move(local_models)), options_(options) {
    if (local_.empty()) throw DataError("TpGmm: no frames");
  }

  std::size_t frames() const { return local_.size(); }
  const std::vector<Gmm<P>>& local_models() const { return local_; }

  // The GMMs moved by the given task parameters, one per frame.
  std::vector<Gmm<P>> global_models(std::span<const TaskParameters<P>> frames) const {
    if (frames.size() != local_.size())
      throw DimensionError("TpGmm: " + std::to_string(frames.size()) + " task parameters for " +
                           std::to_string(local_.size()) + " frames");
    std::vector<Gmm<P>> out;
    for (std::size_t j = 0; j < local_.size(); ++j) out.push_back(frames[j].to_global(local_[j]));
    return out;
  }

  // Steps 1-3 at every input.
  Reproduction reproduce(std::span<const TaskParameters<P>> frames,
                         std::span<const InputPoint> inputs) const;
  Reproduction reproduce(const std::vector<TaskParameters<P>>& frames,
                         const std::vector<InputPoint>& inputs) const {
    return reproduce(std::span<const TaskParameters<P>>(frames), std::span<const InputPoint>(inputs));
  }

 private:
  std::vector<Gmm<P>> local_;
  TpGmmOptions options_;
};

// Outside the class, so that it is not inline: for the products declared in
// engine/instantiations/tpgmm_extern.hpp it is compiled once, there.
template <class P, std::size_t... In>
auto TpGmm<P, In...>::reproduce(std::span<const TaskParameters<P>> frames,
                                std::span<const InputPoint> inputs) const -> Reproduction {
  if (inputs.empty()) throw DataError("TpGmm::reproduce: no inputs");
  Reproduction out{global_models(frames), {}, {}};
  for (const Gmm<P>& g : out.global_models)
    out.frame_gmr.push_back(Regression(g, options_.gmr)(inputs));
  std::vector<Gaussian<Output>> factors;
  factors.reserve(frames.size());
  ProductOptions<Output> product_options{options_.product, options_.product_parallel_transport, {}};
  out.product.reserve(inputs.size());
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    factors.clear();
    for (std::size_t j = 0; j < frames.size(); ++j) factors.push_back(out.frame_gmr[j][s].gaussian);
    out.product.push_back(product<Output>(std::span<const Gaussian<Output>>(factors), product_options));
  }
  return out;
}

}  // namespace riemlab

#include "engine/instantiations/tpgmm_extern.hpp"
