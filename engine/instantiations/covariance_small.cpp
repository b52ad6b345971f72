// Explicit instantiations of the covariance check (gaussian/gaussian.hpp) for 1x1, 2x2 and 3x3
// matrices, compiled once (declared extern in gaussian_extern.hpp).
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

template Eigen::Matrix<double, 1, 1> checked_covariance(
    const Eigen::Matrix<double, 1, 1>&, std::string_view);
template Eigen::Matrix<double, 2, 2> checked_covariance(
    const Eigen::Matrix<double, 2, 2>&, std::string_view);
template Eigen::Matrix<double, 3, 3> checked_covariance(
    const Eigen::Matrix<double, 3, 3>&, std::string_view);

}  // namespace riemlab
