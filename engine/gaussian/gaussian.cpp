// The Riemannian Gaussian on a run-time manifold (eq. 6), and the Gauss-Newton bookkeeping
// every estimate shares (eqs. 8-11).
#include "engine/gaussian/gaussian.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/gaussian/gauss_newton.hpp"
#include "engine/linalg/cholesky.hpp"
#include "engine/linalg/scratch.hpp"

namespace riemlab {
namespace {

std::string context_of(const Manifold& m) {
  std::string c = "Gaussian on ";  // (appended: GCC 12 warns -Wrestrict falsely on "..." + name)
  c += m.name();
  return c;
}

// The mean checked and projected; the message with the manifold's name is built only for a bad
// one (building it for every Gaussian cost an allocation).
Eigen::VectorXd validated_mean(const Manifold& m, ConstVectorRef mean) {
  if (mean.size() != m.ambient_dim()) m.check_point_size(mean.size(), context_of(m) + ": mean");
  try {
    m.check_point(mean, "mean");
  } catch (const DomainError&) {
    m.check_point(mean, context_of(m) + ": mean");
    throw;
  }
  return m.project(mean);
}

// checked_covariance (covariance.hpp) with one Cholesky factorisation, kept: the symmetric part of
// the covariance, whose factor `cholesky` then holds.
Eigen::MatrixXd validated_covariance(const Manifold& m, ConstMatrixRef covariance,
                                     Cholesky<Eigen::Dynamic>& cholesky) {
  if (covariance.rows() != m.dim() || covariance.cols() != m.dim())
    m.check_matrix_size(covariance.rows(), covariance.cols(), context_of(m) + ": covariance");
  if (!covariance.allFinite())
    throw_covariance_error(CovarianceDefect::kNonFinite, covariance, context_of(m));
  const double scale = std::max(1.0, covariance.cwiseAbs().maxCoeff());
  if ((covariance - covariance.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * scale)
    throw_covariance_error(CovarianceDefect::kAsymmetric, covariance, context_of(m));
  Eigen::MatrixXd sym = 0.5 * (covariance + covariance.transpose());
  cholesky.compute(sym);
  if (!cholesky.positive_definite())
    throw_covariance_error(CovarianceDefect::kNotPositiveDefinite, covariance, context_of(m));
  return sym;
}

}  // namespace

Gaussian<Manifold>::Gaussian(const Manifold& manifold, ConstVectorRef mean,
                             ConstMatrixRef covariance)
    : manifold_(manifold),
      mean_(validated_mean(manifold, mean)),
      at_mean_(manifold, mean_) {
  Cholesky<Eigen::Dynamic> cholesky;
  covariance_ = validated_covariance(manifold, covariance, cholesky);
  lower_ = cholesky.lower();
  cholesky.inverse_into(precision_);
  log_normalizer_ =
      -0.5 * (dim() * std::log(2.0 * std::numbers::pi) + cholesky.log_determinant());
}

double Gaussian<Manifold>::mahalanobis_squared(ConstVectorRef x) const {
  if (x.size() != manifold_.ambient_dim())
    manifold_.check_point_size(x.size(), "Gaussian on " + manifold_.name() + ": point x");
  ScratchVector v(dim());
  at_mean_.log(x, v.vector());
  return quadratic_form(precision_, v.data());
}

double Gaussian<Manifold>::density(ConstVectorRef x) const { return std::exp(log_density(x)); }

Gaussian<Manifold> Gaussian<Manifold>::transported_to(ConstVectorRef new_mean) const {
  const Eigen::MatrixXd r = manifold_.transport(mean_, new_mean);
  return Gaussian(manifold_, new_mean, r * covariance_ * r.transpose());
}

std::string ConvergenceReport::to_string() const {
  return std::string(converged ? "converged" : "NOT converged") + " in " +
         std::to_string(iterations) + " iterations, final |Delta| = " + format(final_step);
}

namespace detail {

bool record_step(ConvergenceReport& report, double step, const GaussNewtonOptions& options,
                 std::string_view operation) {
  if (!std::isfinite(step))
    throw ConvergenceError(std::string(operation) + ": Gauss-Newton produced a non-finite step "
                           "at iteration " + std::to_string(report.iterations + 1));
  ++report.iterations;
  report.final_step = step;
  report.steps.push_back(step);
  report.converged = step < options.tolerance;
  return report.converged || report.iterations >= options.max_iterations;
}

void finish(const ConvergenceReport& report, const GaussNewtonOptions& options,
            std::string_view operation) {
  if (!report.converged && options.throw_if_not_converged)
    throw ConvergenceError(std::string(operation) + ": Gauss-Newton did not converge: " +
                           report.to_string() + " (tolerance " + format(options.tolerance) + ")");
}

void check_options(const GaussNewtonOptions& options, std::string_view operation) {
  if (!(options.tolerance > 0.0) || options.max_iterations < 1)
    throw Error(std::string(operation) + ": Gauss-Newton needs tolerance > 0 and max_iterations "
                ">= 1 (got " + format(options.tolerance) + ", " +
                std::to_string(options.max_iterations) + ")");
}

}  // namespace detail
}  // namespace riemlab
