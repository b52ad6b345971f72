// Explicit instantiations of the Riemannian Gaussian (gaussian/gaussian.hpp, eq. 6) on R^1 and
// R^3, compiled once (declared extern in gaussian_extern.hpp).
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

template class Gaussian<R1>;
template class Gaussian<R3>;

}  // namespace riemlab
