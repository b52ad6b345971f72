// The errors of checked_covariance (covariance.hpp), worded here once for every matrix size.
#include <string>

#include "engine/gaussian/covariance.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab {

void throw_covariance_error(CovarianceDefect defect, const Eigen::MatrixXd& sigma,
                            std::string_view context) {
  const std::string what = std::string(context) + ": covariance " + format(sigma);
  switch (defect) {
    case CovarianceDefect::kNonFinite:
      throw CovarianceError(what + " has non-finite entries");
    case CovarianceDefect::kAsymmetric: {
      const double asym = (sigma - sigma.transpose()).cwiseAbs().maxCoeff();
      throw CovarianceError(what + " is not symmetric (largest |S - S^T| entry " + format(asym) + ")");
    }
    case CovarianceDefect::kNotPositiveDefinite: {
      const Eigen::MatrixXd sym = 0.5 * (sigma + sigma.transpose());
      const double lowest = symmetric_eigen<Eigen::Dynamic>(sym).values.minCoeff();
      throw CovarianceError(what + " is not positive definite (smallest eigenvalue " + format(lowest) + ")");
    }
  }
  throw CovarianceError(what + " is refused");  // unreachable: every defect is handled above
}

}  // namespace riemlab
