// Explicit instantiations of the covariance check (gaussian/gaussian.hpp) for the 9x9 and 12x12
// matrices of the bimanual poses, compiled once (declared extern in gaussian_extern.hpp).
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

template Eigen::Matrix<double, 9, 9> checked_covariance(
    const Eigen::Matrix<double, 9, 9>&, std::string_view);
template Eigen::Matrix<double, 12, 12> checked_covariance(
    const Eigen::Matrix<double, 12, 12>&, std::string_view);

}  // namespace riemlab
