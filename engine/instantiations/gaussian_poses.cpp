// Explicit instantiations of the Riemannian Gaussian (gaussian/gaussian.hpp, eq. 6) on the
// bimanual pose manifold and its input part, compiled once (declared extern in
// gaussian_extern.hpp).
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

template class Gaussian<instantiated::Bimanual>;
template class Gaussian<instantiated::BimanualInput>;

}  // namespace riemlab
