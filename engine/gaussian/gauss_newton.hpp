// Gauss-Newton on the manifold (paper eqs. 8-11): what every estimate of the engine shares, its
// options and its report. Each operation (mle, product, conditioning, GMR's mean) maximises
// f = -1/2 eps^T W eps by Delta = -(J^T W J)^-1 J^T W eps, mu <- Exp_mu(Delta), until |Delta| is
// below a tolerance (Table II; docs/conventions.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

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

  std::string to_string() const;
  // Back to no steps, keeping the storage (loops that reuse a report do not allocate).
  void reset() {
    iterations = 0;
    final_step = 0.0;
    converged = false;
    steps.clear();
  }
};

// A Gaussian estimate with the report of the loop that produced it.
template <class M>
struct Estimate {
  Gaussian<M> gaussian;
  ConvergenceReport report;
};

namespace detail {

// Records a step; returns true when the loop should stop. Throws on a non-finite step.
bool record_step(ConvergenceReport& report, double step, const GaussNewtonOptions& options,
                 std::string_view operation);
// Throws ConvergenceError if the loop did not converge and the options ask for it.
void finish(const ConvergenceReport& report, const GaussNewtonOptions& options,
            std::string_view operation);
// Throws Error for a tolerance <= 0 or max_iterations < 1.
void check_options(const GaussNewtonOptions& options, std::string_view operation);

}  // namespace detail
}  // namespace riemlab
