// Gauss-Newton on the manifold (paper eqs. 8-11): every estimate of the engine maximises
// f = -1/2 eps^T W eps by Delta = -(J^T W J)^-1 J^T W eps, mu <- Exp_mu(Delta), until |Delta| is
// below a tolerance. This header holds what the operations share: options and the report.
#pragma once

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {

struct GaussNewtonOptions {
  double tolerance = 1e-10;   // stop when |Delta| < tolerance
  int max_iterations = 100;   // iteration cap
  // Reaching the cap without convergence raises ConvergenceError; set false to get the last
  // iterate with report.converged == false instead (as Fig. 9 does without transport).
  bool throw_if_not_converged = true;
};

struct ConvergenceReport {
  int iterations = 0;          // Gauss-Newton steps taken
  double final_step = 0.0;     // |Delta| of the last step
  bool converged = false;      // final_step < tolerance within the cap
  std::vector<double> steps;   // |Delta| of every step, in order

  std::string to_string() const {
    return std::string(converged ? "converged" : "NOT converged") + " in " +
           std::to_string(iterations) + " iterations, final |Delta| = " + format(final_step);
  }
};

// A Gaussian estimate with the report of the loop that produced it.
template <Manifold M>
struct Estimate {
  Gaussian<M> gaussian;
  ConvergenceReport report;
};

namespace detail {

// Records a step; returns true when the loop should stop. Throws on a non-finite step.
inline bool record_step(ConvergenceReport& report, double step, const GaussNewtonOptions& options,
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

inline void finish(const ConvergenceReport& report, const GaussNewtonOptions& options,
                   std::string_view operation) {
  if (!report.converged && options.throw_if_not_converged)
    throw ConvergenceError(std::string(operation) + ": Gauss-Newton did not converge: " +
                           report.to_string() + " (tolerance " + format(options.tolerance) + ")");
}

inline void check_options(const GaussNewtonOptions& options, std::string_view operation) {
  if (!(options.tolerance > 0.0) || options.max_iterations < 1)
    throw Error(std::string(operation) + ": Gauss-Newton needs tolerance > 0 and max_iterations "
                ">= 1 (got " + format(options.tolerance) + ", " +
                std::to_string(options.max_iterations) + ")");
}

}  // namespace detail
}  // namespace riemlab
