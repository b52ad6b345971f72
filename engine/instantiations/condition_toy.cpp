// Explicit instantiation of the conditioning of a Gaussian (gaussian/condition.hpp, eqs. 16-18)
// on time x S^2 given the time (the toy example's GMR), declared extern in condition_extern.hpp.
#include "engine/gaussian/condition.hpp"

namespace riemlab {

template class Conditioner<instantiated::R1xS2, 0>;

}  // namespace riemlab
