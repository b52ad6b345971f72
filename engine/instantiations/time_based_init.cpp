// Explicit instantiations of the time-based initialisation of a GMM (mixture/time_based_init.hpp)
// for the manifolds of manifolds.hpp (declared extern in time_based_init_extern.hpp).
#include "engine/mixture/time_based_init.hpp"

namespace riemlab {

template Gmm<instantiated::R1xS2> init_time_based<instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, std::span<const double>, int,
    const TimeBasedOptions<instantiated::R1xS2>&);
template Gmm<instantiated::R1xS2> init_time_based<0, instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, int, const TimeBasedOptions<instantiated::R1xS2>&);

}  // namespace riemlab
