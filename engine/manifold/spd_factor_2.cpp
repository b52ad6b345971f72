// The SPD factor for SPD(2) (spd_factor_impl.hpp).
#include "engine/manifold/spd_factor_impl.hpp"

namespace riemlab::spd_detail {

FactorPtr make_spd2() { return std::make_shared<const SpdFactor<2>>(2); }

}  // namespace riemlab::spd_detail
