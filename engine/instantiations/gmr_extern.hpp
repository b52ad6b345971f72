// Extern declarations of GMR (mixture/gmr.hpp, eqs. 19-25)
// for the manifolds of manifolds.hpp, compiled once in gmr.cpp beside this file.
// Included at the end of engine/mixture/gmr.hpp.
#pragma once

#include "engine/mixture/gmr.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template class Gmr<instantiated::R1xS2, 0>;

}  // namespace riemlab
