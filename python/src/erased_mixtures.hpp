// The mixtures part of ManifoldImpl<M> (erased_impl.hpp): EM (Sec. III-C), its k-means++ and
// time-based initialisations. RIEMLAB_PYTHON_MIXTURES(M) instantiates it.
#pragma once

#include <optional>
#include <random>

#include "engine/typed/em.hpp"
#include "engine/typed/kmeans.hpp"
#include "engine/typed/time_based_init.hpp"
#include "python/src/erased_impl.hpp"

namespace riemlab::python::erased {

template <StaticManifold M>
GmmPtr ManifoldImpl<M>::init_time_based(Rows x, const double* times, int k,
                                        const TimeBasedSettings& s) const {
  TimeBasedOptions<M> options{s.regularization, s.bins, s.mean, std::nullopt};
  if (s.initial_mean) options.initial_mean = vector_at<typename M::Point>(s.initial_mean);
  return erased::adopt(riemlab::init_time_based<M>(
      rows_as<typename M::Point>(x), std::span<const double>(times, x.rows), k, options));
}
// k-means++ seeding from one std::mt19937_64(seed).
template <StaticManifold M>
GmmPtr ManifoldImpl<M>::init_kmeans(Rows x, int k, std::uint64_t seed,
                                    const Regularization& regularization,
                                    const KMeansOptions& options) const {
  std::mt19937_64 rng(seed);
  return erased::adopt(
      riemlab::init_kmeans<M>(rows_as<typename M::Point>(x), k, rng, regularization, options));
}
template <StaticManifold M>
FittedGmm ManifoldImpl<M>::fit_em(Rows x, const GmmBase& initial, const EmOptions& options) const {
  EmFit<M> fit = riemlab::fit_em<M>(rows_as<typename M::Point>(x),
                                    unwrap<M>(initial, "EM: initial model"), options);
  return {erased::adopt(std::move(fit.gmm)), std::move(fit.report)};
}

}  // namespace riemlab::python::erased

// Instantiates the mixtures part for one manifold.
#define RIEMLAB_PYTHON_MIXTURES(...)                                                              \
  template riemlab::python::GmmPtr riemlab::python::erased::ManifoldImpl<__VA_ARGS__>::init_time_based( \
      riemlab::python::Rows, const double*, int, const riemlab::python::TimeBasedSettings&) const;      \
  template riemlab::python::GmmPtr riemlab::python::erased::ManifoldImpl<__VA_ARGS__>::init_kmeans(     \
      riemlab::python::Rows, int, std::uint64_t, const riemlab::Regularization&,                      \
      const riemlab::KMeansOptions&) const;                                                           \
  template riemlab::python::FittedGmm riemlab::python::erased::ManifoldImpl<__VA_ARGS__>::fit_em(      \
      riemlab::python::Rows, const riemlab::python::GmmBase&, const riemlab::EmOptions&) const;
