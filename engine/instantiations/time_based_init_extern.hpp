// Extern declarations of the time-based initialisation of a GMM (mixture/time_based_init.hpp)
// for the manifolds of manifolds.hpp, compiled once in time_based_init.cpp beside this file.
// Included at the end of engine/mixture/time_based_init.hpp.
#pragma once

#include "engine/mixture/time_based_init.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template Gmm<instantiated::R1xS2> init_time_based<instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, std::span<const double>, int,
    const TimeBasedOptions<instantiated::R1xS2>&);
extern template Gmm<instantiated::R1xS2> init_time_based<0, instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, int, const TimeBasedOptions<instantiated::R1xS2>&);

}  // namespace riemlab
