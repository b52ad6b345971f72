// Explicit instantiations of the covariance check (gaussian/gaussian.hpp) for dynamic-size
// matrices (read from configuration files), compiled once (declared extern in gaussian_extern.hpp).
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

template Eigen::MatrixXd checked_covariance(const Eigen::MatrixXd&, std::string_view);

}  // namespace riemlab
