// Explicit instantiations of EM (mixture/em.hpp, Sec. III-C)
// for the manifolds of manifolds.hpp (declared extern in em_extern.hpp).
#include "engine/mixture/em.hpp"

namespace riemlab {

template EmFit<instantiated::R1xS2> fit_em<instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, const Gmm<instantiated::R1xS2>&, const EmOptions&);
template EmFit<instantiated::R1xS2> fit_em<instantiated::R1xS2>(
    const std::vector<instantiated::R1xS2::Point>&, const Gmm<instantiated::R1xS2>&,
    const EmOptions&);

}  // namespace riemlab
