// TP-GMM reproduction, Sec. III-D (tpgmm.hpp).
#include "engine/mixture/tpgmm.hpp"

#include <string>

namespace riemlab {

TpGmm<Manifold>::TpGmm(std::vector<Gmm<Manifold>> local_models,
                       std::span<const int> input_factors, const TpGmmOptions& options)
    : local_(std::move(local_models)),
      inputs_(input_factors.begin(), input_factors.end()),
      options_(options) {
  if (local_.empty()) throw DataError("TpGmm: no frames");
  for (std::size_t j = 1; j < local_.size(); ++j)
    if (!(local_[j].manifold() == local_[0].manifold()))
      throw DimensionError("TpGmm: frame " + std::to_string(j) + "'s GMM is on " +
                           local_[j].manifold().name() + ", frame 0's on " +
                           local_[0].manifold().name());
  const FactorSplit check(local_[0].manifold(), inputs_);  // a bad split is refused here
}

std::vector<Gmm<Manifold>> TpGmm<Manifold>::global_models(
    std::span<const TaskParameters<Manifold>> frames) const {
  if (frames.size() != local_.size())
    throw DimensionError("TpGmm: " + std::to_string(frames.size()) + " task parameters for " +
                         std::to_string(local_.size()) + " frames");
  std::vector<Gmm<Manifold>> out;
  for (std::size_t j = 0; j < local_.size(); ++j) out.push_back(frames[j].to_global(local_[j]));
  return out;
}

auto TpGmm<Manifold>::reproduce(std::span<const TaskParameters<Manifold>> frames,
                                ConstMatrixRef inputs) const -> Reproduction {
  if (inputs.cols() == 0) throw DataError("TpGmm::reproduce: no inputs");
  Reproduction out{global_models(frames), {}, {}};
  for (const Gmm<Manifold>& g : out.global_models)
    out.frame_gmr.push_back(Gmr<Manifold>(g, inputs_, options_.gmr).batch(inputs));
  std::vector<Gaussian<Manifold>> factors;
  factors.reserve(frames.size());
  const ProductOptions<Manifold> product_options{options_.product,
                                                 options_.product_parallel_transport, {}};
  out.product.reserve(inputs.cols());
  for (Eigen::Index s = 0; s < inputs.cols(); ++s) {
    factors.clear();
    for (std::size_t j = 0; j < frames.size(); ++j)
      factors.push_back(out.frame_gmr[j][s].gaussian);
    out.product.push_back(product(factors, product_options));
  }
  return out;
}

}  // namespace riemlab
