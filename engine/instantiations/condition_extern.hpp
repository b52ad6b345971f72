// Extern declarations of the conditioning of a Gaussian (gaussian/condition.hpp, eqs. 16-18)
// for the manifolds of manifolds.hpp, compiled once beside this file (condition_toy.cpp,
// condition_poses.cpp: one each, so that neither compiler process needs more than 800 MB).
// Included at the end of engine/gaussian/condition.hpp.
#pragma once

#include "engine/gaussian/condition.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template class Conditioner<instantiated::R1xS2, 0>;
extern template class Conditioner<instantiated::Bimanual, 0, 1, 2>;

}  // namespace riemlab
