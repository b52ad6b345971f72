// Extern declarations of the TP-GMM reproduction (mixture/tpgmm.hpp, Sec. III-D)
// for the manifolds of manifolds.hpp, compiled once in tpgmm.cpp beside this file.
// Included at the end of engine/mixture/tpgmm.hpp.
#pragma once

#include "engine/mixture/tpgmm.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template class TpGmm<instantiated::R1xS2, 0>;

}  // namespace riemlab
