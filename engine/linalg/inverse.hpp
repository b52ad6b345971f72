// The inverse of a general square matrix, when it has one: the task parameters' A^-1
// (mixture/task_parameters.hpp, the global -> local map of Sec. III-D).
//
// Eigen's FullPivLU (full pivoting: the rank is read reliably off its pivots), compiled once, at
// dynamic size (inverse.cpp): instantiated for each matrix size in the files that use it, it cost
// each of them about 1.3 s of compiler time per size.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace riemlab {

// A^-1, or nullopt when FullPivLU finds A singular (to its default threshold).
std::optional<Eigen::MatrixXd> inverse_if_invertible(const Eigen::MatrixXd& a);

}  // namespace riemlab
