// Explicit instantiations of the TP-GMM reproduction (mixture/tpgmm.hpp, Sec. III-D)
// for the manifolds of manifolds.hpp (declared extern in tpgmm_extern.hpp).
#include "engine/mixture/tpgmm.hpp"

namespace riemlab {

template class TpGmm<instantiated::R1xS2, 0>;

}  // namespace riemlab
