// Explicit instantiations of the Riemannian Gaussian (gaussian/gaussian.hpp, eq. 6) on S^2, S^3
// and R^1 x S^2, compiled once (declared extern in gaussian_extern.hpp).
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

template class Gaussian<S2>;
template class Gaussian<S3>;
template class Gaussian<instantiated::R1xS2>;

}  // namespace riemlab
