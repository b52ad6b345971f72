// Explicit instantiation of the conditioning of a Gaussian (gaussian/condition.hpp, eqs. 16-18)
// on the bimanual poses given (x_L, q_L, x_R) (the pose model of Sec. IV), declared extern in
// condition_extern.hpp.
#include "engine/gaussian/condition.hpp"

namespace riemlab {

template class Conditioner<instantiated::Bimanual, 0, 1, 2>;

}  // namespace riemlab
