// The SPD factor for SPD(3) (spd_factor_impl.hpp).
#include "engine/manifold/spd_factor_impl.hpp"

namespace riemlab::spd_detail {

FactorPtr make_spd3() { return std::make_shared<const SpdFactor<3>>(3); }

}  // namespace riemlab::spd_detail
