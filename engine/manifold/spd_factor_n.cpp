// The SPD factor for SPD(n) for n other than 2 and 3 (spd_factor_impl.hpp).
#include "engine/manifold/spd_factor_impl.hpp"

namespace riemlab::spd_detail {

FactorPtr make_spd_n(int n) { return std::make_shared<const SpdFactor<Eigen::Dynamic>>(n); }

}  // namespace riemlab::spd_detail
