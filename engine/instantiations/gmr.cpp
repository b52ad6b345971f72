// Explicit instantiations of GMR (mixture/gmr.hpp, eqs. 19-25)
// for the manifolds of manifolds.hpp (declared extern in gmr_extern.hpp).
#include "engine/mixture/gmr.hpp"

namespace riemlab {

template class Gmr<instantiated::R1xS2, 0>;

}  // namespace riemlab
