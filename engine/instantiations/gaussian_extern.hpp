// Extern declarations of the Riemannian Gaussian (gaussian/gaussian.hpp, eq. 6) for the
// manifolds of manifolds.hpp, and of its covariance check for their matrix sizes, compiled once
// in the .cpp files named below, beside this file. Included at the end of
// engine/gaussian/gaussian.hpp.
//
// checked_covariance is the costliest template of the engine to compile (its eigensolver, for the
// message of a matrix that is not positive definite, takes about 8 s and 300 MB per matrix size),
// hence a file per few sizes.
#pragma once

#include "engine/gaussian/gaussian.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

// covariance_small.cpp: the covariance check of 1x1, 2x2, 3x3 matrices
extern template Eigen::Matrix<double, 1, 1> checked_covariance(
    const Eigen::Matrix<double, 1, 1>&, std::string_view);
extern template Eigen::Matrix<double, 2, 2> checked_covariance(
    const Eigen::Matrix<double, 2, 2>&, std::string_view);
extern template Eigen::Matrix<double, 3, 3> checked_covariance(
    const Eigen::Matrix<double, 3, 3>&, std::string_view);

// covariance_poses.cpp: the covariance check of the 9x9 and 12x12 matrices of the bimanual poses
extern template Eigen::Matrix<double, 9, 9> checked_covariance(
    const Eigen::Matrix<double, 9, 9>&, std::string_view);
extern template Eigen::Matrix<double, 12, 12> checked_covariance(
    const Eigen::Matrix<double, 12, 12>&, std::string_view);

// covariance_dynamic.cpp: the covariance check of dynamic-size matrices (configuration files)
extern template Eigen::MatrixXd checked_covariance(const Eigen::MatrixXd&, std::string_view);

// gaussian_spheres.cpp: the Gaussian on S^2, S^3 and R^1 x S^2
extern template class Gaussian<S2>;
extern template class Gaussian<S3>;
extern template class Gaussian<instantiated::R1xS2>;

// gaussian_poses.cpp: the Gaussian on R^1, R^3 and the bimanual poses
extern template class Gaussian<R1>;
extern template class Gaussian<R3>;
extern template class Gaussian<instantiated::Bimanual>;
extern template class Gaussian<instantiated::BimanualInput>;

}  // namespace riemlab
