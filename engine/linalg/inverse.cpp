// Eigen's FullPivLU at dynamic size, instantiated here only (inverse.hpp).
#include "engine/linalg/inverse.hpp"

#include <Eigen/LU>

namespace riemlab {

std::optional<Eigen::MatrixXd> inverse_if_invertible(const Eigen::MatrixXd& a) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (!lu.isInvertible()) return std::nullopt;
  return Eigen::MatrixXd(lu.solve(Eigen::MatrixXd::Identity(a.rows(), a.cols())));
}

}  // namespace riemlab
