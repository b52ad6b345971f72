// Extern declarations of the weighted maximum likelihood estimate (gaussian/mle.hpp, eq. 7)
// for the manifolds of manifolds.hpp, compiled once in mle.cpp beside this file.
// Included at the end of engine/gaussian/mle.hpp.
#pragma once

#include "engine/gaussian/mle.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template Estimate<R3> mle<R3>(
    std::span<const R3::Point>, std::span<const double>, const MleOptions<R3>&);
extern template Estimate<R3> mle<R3>(
    const std::vector<R3::Point>&, const std::vector<double>&, const MleOptions<R3>&);
extern template Estimate<S2> mle<S2>(
    std::span<const S2::Point>, std::span<const double>, const MleOptions<S2>&);
extern template Estimate<S2> mle<S2>(
    const std::vector<S2::Point>&, const std::vector<double>&, const MleOptions<S2>&);
extern template Estimate<S3> mle<S3>(
    std::span<const S3::Point>, std::span<const double>, const MleOptions<S3>&);
extern template Estimate<S3> mle<S3>(
    const std::vector<S3::Point>&, const std::vector<double>&, const MleOptions<S3>&);
extern template Estimate<instantiated::R1xS2> mle<instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, std::span<const double>,
    const MleOptions<instantiated::R1xS2>&);
extern template Estimate<instantiated::R1xS2> mle<instantiated::R1xS2>(
    const std::vector<instantiated::R1xS2::Point>&, const std::vector<double>&,
    const MleOptions<instantiated::R1xS2>&);
extern template Estimate<instantiated::Bimanual> mle<instantiated::Bimanual>(
    std::span<const instantiated::Bimanual::Point>, std::span<const double>,
    const MleOptions<instantiated::Bimanual>&);
extern template Estimate<instantiated::Bimanual> mle<instantiated::Bimanual>(
    const std::vector<instantiated::Bimanual::Point>&, const std::vector<double>&,
    const MleOptions<instantiated::Bimanual>&);

}  // namespace riemlab
