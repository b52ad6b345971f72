// TP-GMM (Sec. III-D) on a product type known at compile time: a typed front end of
// TpGmm<Manifold> (mixture/tpgmm.hpp).
#pragma once

#include <span>
#include <vector>

#include "engine/mixture/tpgmm.hpp"
#include "engine/typed/gmr.hpp"
#include "engine/typed/task_parameters.hpp"

namespace riemlab {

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
      : local_(std::move(local_models)),
        impl_(runtime_models(local_), detail::runtime_factors<P>({In...}), options) {}

  std::size_t frames() const { return local_.size(); }
  const std::vector<Gmm<P>>& local_models() const { return local_; }
  const TpGmm<riemlab::Manifold>& runtime() const { return impl_; }

  // The GMMs moved by the given task parameters, one per frame.
  std::vector<Gmm<P>> global_models(std::span<const TaskParameters<P>> frames) const {
    std::vector<Gmm<P>> out;
    for (auto& g : impl_.global_models(runtime_frames(frames))) out.emplace_back(std::move(g));
    return out;
  }

  // Steps 1-3 at every input.
  Reproduction reproduce(std::span<const TaskParameters<P>> frames,
                         std::span<const InputPoint> inputs) const {
    auto r = impl_.reproduce(runtime_frames(frames), columns<Input>(inputs));
    Reproduction out;
    for (auto& g : r.global_models) out.global_models.emplace_back(std::move(g));
    for (auto& steps : r.frame_gmr) {
      out.frame_gmr.emplace_back();
      for (auto& s : steps) out.frame_gmr.back().push_back(detail::typed<Output>(std::move(s)));
    }
    for (auto& e : r.product) out.product.push_back(detail::typed<Output>(std::move(e)));
    return out;
  }
  Reproduction reproduce(const std::vector<TaskParameters<P>>& frames,
                         const std::vector<InputPoint>& inputs) const {
    return reproduce(std::span<const TaskParameters<P>>(frames),
                     std::span<const InputPoint>(inputs));
  }

 private:
  static std::vector<riemlab::Gmm<riemlab::Manifold>> runtime_models(
      const std::vector<Gmm<P>>& local) {
    if (local.empty()) throw DataError("TpGmm: no frames");
    std::vector<riemlab::Gmm<riemlab::Manifold>> out;
    for (const Gmm<P>& g : local) out.push_back(g.runtime());
    return out;
  }
  static std::vector<riemlab::TaskParameters<riemlab::Manifold>> runtime_frames(
      std::span<const TaskParameters<P>> frames) {
    std::vector<riemlab::TaskParameters<riemlab::Manifold>> out;
    for (const TaskParameters<P>& f : frames) out.push_back(f.runtime());
    return out;
  }

  std::vector<Gmm<P>> local_;
  TpGmm<riemlab::Manifold> impl_;
};

}  // namespace riemlab
