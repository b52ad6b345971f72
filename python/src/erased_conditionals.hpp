// The conditionals part of GaussianImpl<M> and GmmImpl<M> (erased_impl.hpp): conditioning (16-18)
// and GMR (19-25) on the supported splits of a product into input and output factors, in
// kConditionalParts<M> parts (erased_splits.hpp chooses the part of a split; python/CMakeLists.txt
// puts each part in a translation unit). RIEMLAB_PYTHON_CONDITIONALS(Part, M) instantiates part
// Part (0-based) of M; a manifold of one factor has none (its condition and gmr throw).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "engine/typed/condition.hpp"
#include "engine/typed/gmr.hpp"
#include "python/src/erased_impl.hpp"
#include "python/src/erased_splits.hpp"

namespace riemlab::python::erased {

// GMR prepared once from a GMM on P with the factors In... as input.
template <class P, std::size_t... In>
class GmrImpl final : public GmrBase {
  using Regression = Gmr<P, In...>;
  using Input = typename Regression::Input;
  using Output = typename Regression::Output;

 public:
  GmrImpl(const Gmm<P>& gmm, const GmrOptions& options) : gmr_(gmm, options) {}
  const ManifoldApi& input() const override { return manifold_api<Input>(); }
  const ManifoldApi& output() const override { return manifold_api<Output>(); }

  // The engine's batch call is a loop of single calls (gmr.hpp); this one names the failing row.
  std::vector<GmrAnswer> predict(Rows inputs) const override {
    const auto x = rows_as<typename Input::Point>(inputs);
    const ManifoldApi& output_api = manifold_api<Output>();
    std::vector<GmrAnswer> out;
    out.reserve(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      GmrResult<Output> r = indexed("GMR", "input", i, [&] { return gmr_(x[i]); });
      out.push_back({output_api.adopt(&r.gaussian), std::move(r.responsibilities),
                     std::move(r.mean_report)});
    }
    return out;
  }

 private:
  Regression gmr_;
};

template <class P, class Seq>
struct GmrImplOf;
template <class P, std::size_t... In>
struct GmrImplOf<P, std::index_sequence<In...>> {
  using type = GmrImpl<P, In...>;
};

template <class P, unsigned Mask>
GmrPtr make_gmr(const Gmm<P>& gmm, const GmrOptions& options) {
  return std::make_shared<const typename GmrImplOf<P, FactorsOf<P, Mask>>::type>(gmm, options);
}

// The part's tables, indexed by mask - 1: its splits' functions, nullptr for the others.
template <class P, unsigned Part, unsigned Mask>
constexpr bool in_part() {
  return Splits<P>::split_supported(Mask) && Splits<P>::part_of(Mask) == Part;
}
template <class P, unsigned Part, unsigned Mask>
constexpr typename Splits<P>::ConditionFn condition_in_part() {
  if constexpr (in_part<P, Part, Mask>())
    return &SplitOpsOf<P, FactorsOf<P, Mask>>::type::condition;
  else
    return nullptr;
}
template <class P, unsigned Part, unsigned Mask>
constexpr typename Splits<P>::GmrFn gmr_in_part() {
  if constexpr (in_part<P, Part, Mask>())
    return &make_gmr<P, Mask>;
  else
    return nullptr;
}
template <class P, unsigned Part, unsigned... M>
constexpr auto condition_table(std::integer_sequence<unsigned, M...>) {
  using ConditionFn = typename Splits<P>::ConditionFn;
  return std::array<ConditionFn, sizeof...(M)>{condition_in_part<P, Part, M + 1>()...};
}
template <class P, unsigned Part, unsigned... M>
constexpr auto gmr_table(std::integer_sequence<unsigned, M...>) {
  using GmrFn = typename Splits<P>::GmrFn;
  return std::array<GmrFn, sizeof...(M)>{gmr_in_part<P, Part, M + 1>()...};
}

template <class P, unsigned Part>
std::vector<Estimated> condition_part(const Gaussian<P>& joint, unsigned mask, Rows inputs,
                                      const ConditionOptions& options) {
  static_assert(factor_count<P>() > 1 && Part < kConditionalParts<P>);
  static constexpr auto table =
      condition_table<P, Part>(std::make_integer_sequence<unsigned, Splits<P>::kAll - 1>{});
  if (mask == 0 || mask >= Splits<P>::kAll || !table[mask - 1])
    Splits<P>::unsupported(mask, "condition", "split");
  return table[mask - 1](joint, inputs, options);
}
template <class P, unsigned Part>
GmrPtr gmr_part(const Gmm<P>& gmm, unsigned mask, const GmrOptions& options) {
  static_assert(factor_count<P>() > 1 && Part < kConditionalParts<P>);
  static constexpr auto table =
      gmr_table<P, Part>(std::make_integer_sequence<unsigned, Splits<P>::kAll - 1>{});
  if (mask == 0 || mask >= Splits<P>::kAll || !table[mask - 1])
    Splits<P>::unsupported(mask, "GMR", "split");
  return table[mask - 1](gmm, options);
}

}  // namespace riemlab::python::erased

// Instantiates the conditionals part Part (0 .. kConditionalParts<M> - 1) of one product.
#define RIEMLAB_PYTHON_CONDITIONALS(Part, ...)                                                     \
  template std::vector<riemlab::python::Estimated>                                                 \
  riemlab::python::erased::condition_part<__VA_ARGS__, Part>(                                      \
      const riemlab::Gaussian<__VA_ARGS__>&, unsigned, riemlab::python::Rows,                      \
      const riemlab::ConditionOptions&);                                                           \
  template riemlab::python::GmrPtr riemlab::python::erased::gmr_part<__VA_ARGS__, Part>(           \
      const riemlab::Gmm<__VA_ARGS__>&, unsigned, const riemlab::GmrOptions&);
