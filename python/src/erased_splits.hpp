// The splits part of GaussianImpl<M> and GmmImpl<M> (erased_impl.hpp): marginals, and which code
// conditions (16-18) or regresses (GMR, 19-25) on each split of a product into input and output
// factors.
//
// A split is a set of input factors, some but not all, given as a bit mask. It is supported when
// its input and its output sub-products are supported manifolds themselves (kSupported, from the
// list in python/CMakeLists.txt), since the module returns Gaussians on them; a marginal is
// supported when its sub-product is. The tables below hold one function per mask, nullptr for
// those that are not supported. RIEMLAB_PYTHON_SPLITS(M) instantiates the part.
//
// The conditioning and the GMR of each split are the conditionals part (erased_conditionals.hpp),
// the heaviest code of the module (one Conditioner<P, In...> and one Gmr<P, In...> per split): a
// product's supported splits, in mask order, are dealt in kConditionalParts<P> runs, each
// compiled in its own translation unit (python/CMakeLists.txt), a split's conditioning and GMR
// together since they share most of their instantiations.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "engine/typed/condition.hpp"
#include "engine/typed/gmr.hpp"
#include "python/src/erased_impl.hpp"

namespace riemlab::python::erased {

// The set bits of Mask (below K) as an index sequence: the factors a split takes.
template <unsigned Mask, std::size_t K>
constexpr auto bits_of() {
  std::array<std::size_t, std::popcount(Mask)> out{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < K; ++i)
    if ((Mask >> i) & 1u) out[n++] = i;
  return out;
}
template <auto Array, class Seq = std::make_index_sequence<Array.size()>>
struct ToSequence;
template <auto Array, std::size_t... J>
struct ToSequence<Array, std::index_sequence<J...>> {
  using type = std::index_sequence<Array[J]...>;
};
template <class P, unsigned Mask>
using FactorsOf = typename ToSequence<bits_of<Mask, P::kFactors>()>::type;

// Conditioning with the factors In... of P as input (GMR: make_gmr, erased_conditionals.hpp).
template <class P, std::size_t... In>
struct SplitOps {
  using Conditional = Conditioner<P, In...>;
  using Input = typename Conditional::Input;
  using Output = typename Conditional::Output;
  static constexpr bool kSupported = python::kSupported<Input> && python::kSupported<Output>;

  static std::vector<Estimated> condition(const Gaussian<P>& joint, Rows inputs,
                                          const ConditionOptions& options) {
    const Conditional conditioner(joint, options);
    const auto x = rows_as<typename Input::Point>(inputs);
    const ManifoldApi& output_api = manifold_api<Output>();
    std::vector<Estimated> out;
    out.reserve(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      Estimate<Output> e = indexed("condition", "input", i, [&] { return conditioner(x[i]); });
      out.push_back({output_api.adopt(&e.gaussian), std::move(e.report)});
    }
    return out;
  }
};

template <class P, std::size_t... Fs>
struct MarginalOps {
  using Sub = SubProduct<P, Fs...>;
  static constexpr bool kSupported = python::kSupported<Sub>;
  static GaussianPtr marginal(const Gaussian<P>& joint) {
    const Gaussian<Sub> m = riemlab::marginal<Fs...>(joint);
    return manifold_api<Sub>().adopt(&m);
  }
};

template <class P, class Seq>
struct SplitOpsOf;
template <class P, std::size_t... In>
struct SplitOpsOf<P, std::index_sequence<In...>> {
  using type = SplitOps<P, In...>;
};
template <class P, class Seq>
struct MarginalOpsOf;
template <class P, std::size_t... Fs>
struct MarginalOpsOf<P, std::index_sequence<Fs...>> {
  using type = MarginalOps<P, Fs...>;
};

// Conditioning and GMR on one of the supported splits (mask) of the conditionals part `Part` of P;
// defined in erased_conditionals.hpp and instantiated by RIEMLAB_PYTHON_CONDITIONALS(Part, P).
template <class P, unsigned Part>
std::vector<Estimated> condition_part(const Gaussian<P>& joint, unsigned mask, Rows inputs,
                                      const ConditionOptions& options);
template <class P, unsigned Part>
GmrPtr gmr_part(const Gmm<P>& gmm, unsigned mask, const GmrOptions& options);

// Tables indexed by mask - 1: splits for masks 1 .. 2^K - 2 (some but not all factors),
// marginals for 1 .. 2^K - 1; nullptr where not supported.
template <class P>
struct Splits {
  static constexpr unsigned kAll = (1u << P::kFactors) - 1;
  using ConditionFn = std::vector<Estimated> (*)(const Gaussian<P>&, Rows, const ConditionOptions&);
  using GmrFn = GmrPtr (*)(const Gmm<P>&, const GmrOptions&);
  using ConditionPartFn = std::vector<Estimated> (*)(const Gaussian<P>&, unsigned, Rows,
                                                     const ConditionOptions&);
  using GmrPartFn = GmrPtr (*)(const Gmm<P>&, unsigned, const GmrOptions&);
  using MarginalFn = GaussianPtr (*)(const Gaussian<P>&);

  template <class Ops>
  static constexpr MarginalFn marginal_of() {
    if constexpr (Ops::kSupported) return &Ops::marginal;
    else return nullptr;
  }
  template <unsigned... M>
  static constexpr std::array<bool, sizeof...(M)> splits_supported(
      std::integer_sequence<unsigned, M...>) {
    return {SplitOpsOf<P, FactorsOf<P, M + 1>>::type::kSupported...};
  }
  template <unsigned... Part>
  static constexpr std::array<ConditionPartFn, sizeof...(Part)> condition_parts(
      std::integer_sequence<unsigned, Part...>) {
    return {&condition_part<P, Part>...};
  }
  template <unsigned... Part>
  static constexpr std::array<GmrPartFn, sizeof...(Part)> gmr_parts(
      std::integer_sequence<unsigned, Part...>) {
    return {&gmr_part<P, Part>...};
  }
  template <unsigned... M>
  static constexpr std::array<MarginalFn, sizeof...(M)> marginals(std::integer_sequence<unsigned, M...>) {
    return {marginal_of<typename MarginalOpsOf<P, FactorsOf<P, M + 1>>::type>()...};
  }

  [[noreturn]] static void unsupported(unsigned mask, const char* operation, const char* what) {
    throw DimensionError(std::string(operation) + ": the " + what + " of the factors with mask " +
                         std::to_string(mask) + " of " + P::name() + " is not supported");
  }

  // Whether the split `mask` (1 .. kAll - 1) is supported, and the conditionals part that holds
  // its code: the supported splits, in mask order, are dealt in kConditionalParts<P> runs of
  // (nearly) equal length.
  static constexpr bool split_supported(unsigned mask) {
    constexpr auto table = splits_supported(std::make_integer_sequence<unsigned, kAll - 1>{});
    return mask >= 1 && mask < kAll && table[mask - 1];
  }
  static constexpr unsigned part_of(unsigned mask) {
    unsigned before = 0, count = 0;
    for (unsigned m = 1; m < kAll; ++m) {
      if (!split_supported(m)) continue;
      before += m < mask;
      ++count;
    }
    return before * kConditionalParts<P> / count;
  }
  static std::vector<Estimated> condition(const Gaussian<P>& g, unsigned mask, Rows inputs,
                                          const ConditionOptions& options) {
    static constexpr auto parts =
        condition_parts(std::make_integer_sequence<unsigned, kConditionalParts<P>>{});
    if (!split_supported(mask)) unsupported(mask, "condition", "split");
    return parts[part_of(mask)](g, mask, inputs, options);
  }
  static GmrPtr gmr(const Gmm<P>& gmm, unsigned mask, const GmrOptions& options) {
    static constexpr auto parts =
        gmr_parts(std::make_integer_sequence<unsigned, kConditionalParts<P>>{});
    if (!split_supported(mask)) unsupported(mask, "GMR", "split");
    return parts[part_of(mask)](gmm, mask, options);
  }
  static GaussianPtr marginal(const Gaussian<P>& g, unsigned mask) {
    static constexpr auto table = marginals(std::make_integer_sequence<unsigned, kAll>{});
    if (mask == 0 || mask > kAll || !table[mask - 1]) unsupported(mask, "marginal", "sub-product");
    return table[mask - 1](g);
  }
};

template <StaticManifold M>
GaussianPtr GaussianImpl<M>::marginal(unsigned mask) const {
  if constexpr (factor_count<M>() > 1) {
    return Splits<M>::marginal(g_, mask);
  } else {
    if (mask != 1) throw DimensionError("marginal: " + M::name() + " has one factor (0)");
    return adopt(g_);
  }
}
template <StaticManifold M>
std::vector<Estimated> GaussianImpl<M>::condition(unsigned mask, Rows inputs,
                                                  const ConditionOptions& options) const {
  if constexpr (factor_count<M>() > 1) {
    return Splits<M>::condition(g_, mask, inputs, options);
  } else {
    (void)mask, (void)inputs, (void)options;
    throw DimensionError("condition: " + M::name() + " is not a product of manifolds, so it has "
                         "no input and output factors to condition on");
  }
}
template <StaticManifold M>
GmrPtr GmmImpl<M>::gmr(unsigned mask, const GmrOptions& options) const {
  if constexpr (factor_count<M>() > 1) {
    return Splits<M>::gmr(g_, mask, options);
  } else {
    (void)mask, (void)options;
    throw DimensionError("GMR: " + M::name() + " is not a product of manifolds, so it has no "
                         "input and output factors to regress between");
  }
}

}  // namespace riemlab::python::erased

// Instantiates the splits part for one manifold.
#define RIEMLAB_PYTHON_SPLITS(...)                                                                 \
  template riemlab::python::GaussianPtr riemlab::python::erased::GaussianImpl<__VA_ARGS__>::marginal( \
      unsigned) const;                                                                             \
  template std::vector<riemlab::python::Estimated>                                                 \
  riemlab::python::erased::GaussianImpl<__VA_ARGS__>::condition(unsigned, riemlab::python::Rows,   \
                                                                const riemlab::ConditionOptions&) const; \
  template riemlab::python::GmrPtr riemlab::python::erased::GmmImpl<__VA_ARGS__>::gmr(               \
      unsigned, const riemlab::GmrOptions&) const;
