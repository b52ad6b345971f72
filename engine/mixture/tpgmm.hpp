// Task-parameterized GMM on a product manifold (paper Sec. III-D and IV).
//
// The skill is encoded by one GMM per frame of reference, each learnt from the demonstrations
// expressed in that frame (local data). To reproduce it in a new situation:
//   1. each frame's GMM is moved to the global frame by that frame's new task parameters (A, b),
//      component by component (eqs. 26-27);
//   2. at each input (time step), GMR in every frame gives P_j(x_O | x_I) (eqs. 19-25);
//   3. the frames' Gaussians are multiplied jointly (eqs. 12-15) into the reproduction.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "engine/gaussian/product.hpp"
#include "engine/mixture/gmr.hpp"
#include "engine/mixture/task_parameters.hpp"

namespace riemlab {

struct TpGmmOptions {
  GmrOptions gmr{};                 // GMR in every frame
  GaussNewtonOptions product{};     // the product of the frames' Gaussians
  bool product_parallel_transport = true;
};

template <class P, std::size_t... In>
class TpGmm;

template <>
class TpGmm<Manifold> {
 public:
  struct Reproduction {
    std::vector<Gmm<Manifold>> global_models;                      // [frame]: moved (26-27)
    std::vector<std::vector<GmrResult<Manifold>>> frame_gmr;       // [frame][step]
    std::vector<Estimate<Manifold>> product;                       // [step]: of the frames
  };

  // One GMM per frame, each in its frame's local coordinates, all on one manifold; the input
  // factors of the regression (a FactorSplit of it). Throws DataError (no frames), DimensionError.
  TpGmm(std::vector<Gmm<Manifold>> local_models, std::span<const int> input_factors,
        const TpGmmOptions& options = {});

  std::size_t frames() const { return local_.size(); }
  const std::vector<Gmm<Manifold>>& local_models() const { return local_; }
  const std::vector<int>& input_factors() const { return inputs_; }

  // The GMMs moved by the given task parameters, one per frame.
  std::vector<Gmm<Manifold>> global_models(
      std::span<const TaskParameters<Manifold>> frames) const;

  // Steps 1-3 at every input (the columns of inputs, points of the input factors).
  Reproduction reproduce(std::span<const TaskParameters<Manifold>> frames,
                         ConstMatrixRef inputs) const;

 private:
  std::vector<Gmm<Manifold>> local_;
  std::vector<int> inputs_;
  TpGmmOptions options_;
};

}  // namespace riemlab
