// Explicit instantiations of the conditioning of a Gaussian (gaussian/condition.hpp, eqs. 16-18)
// for the manifolds of manifolds.hpp (declared extern in condition_extern.hpp).
#include "engine/gaussian/condition.hpp"

namespace riemlab {

template class Conditioner<instantiated::R1xS2, 0>;
template class Conditioner<instantiated::Bimanual, 0, 1, 2>;

}  // namespace riemlab
