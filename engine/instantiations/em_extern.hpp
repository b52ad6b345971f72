// Extern declarations of EM (mixture/em.hpp, Sec. III-C)
// for the manifolds of manifolds.hpp, compiled once in em.cpp beside this file.
// Included at the end of engine/mixture/em.hpp.
#pragma once

#include "engine/mixture/em.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template EmFit<instantiated::R1xS2> fit_em<instantiated::R1xS2>(
    std::span<const instantiated::R1xS2::Point>, const Gmm<instantiated::R1xS2>&, const EmOptions&);
extern template EmFit<instantiated::R1xS2> fit_em<instantiated::R1xS2>(
    const std::vector<instantiated::R1xS2::Point>&, const Gmm<instantiated::R1xS2>&,
    const EmOptions&);

}  // namespace riemlab
