// Reproducing a fitted skill: GMR (eqs. 19-25) at each input for a GMM, or for a TP-GMM the GMR
// of every frame moved to a new situation and their product (Sec. III-D); the reproduction's
// files; and its error against a demonstration (held out of the fit, say). What `riemlab
// reproduce` and `riemlab fit --hold-out` run.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/control/tracking.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/mixture/gmr.hpp"
#include "engine/mixture/task_parameters.hpp"

namespace riemlab::learn {

struct Reproduction {
  FactorSplit split;                      // inputs and outputs of the model's manifold
  Eigen::MatrixXd inputs;                 // the input points, one per column
  Eigen::MatrixXd means;                  // the output means, one per column
  std::vector<Eigen::MatrixXd> covariances;  // in the tangent space at each mean
  std::vector<ConvergenceReport> reports;    // of GMR's mean (22-23) or of the frames' product
  std::optional<TrackingResult> tracked;     // track(): a controller's trajectory following it
};

// At every column of `at` (points of the input factors). A TP-GMM needs the new situation's
// frames, one per model frame; a GMM takes none. Throws DimensionError for a bad split or sizes,
// and the engine's errors.
Reproduction reproduce(const Model& model, std::span<const int> inputs, ConstMatrixRef at,
                       const std::vector<TaskParameters<Manifold>>& frames = {},
                       const GmrOptions& options = {});

// The reproduction's means and covariances as the reference of the tracking controller
// (engine/control/tracking.hpp), from `start` (a point of the output; default: the first mean),
// over the whole reference or, with horizon > 0, with a receding horizon of that many steps.
void track(Reproduction& r, const TrackingOptions& options,
           const std::optional<Eigen::VectorXd>& start = {}, int horizon = 0);

// The error of a reproduction against what was demonstrated at the same inputs (the columns of
// `truth`, points of the output): per output factor the root mean square and the largest of the
// factor's geodesic distance (metres for a position, tangent units for an orientation: half the
// rotation angle).
struct FactorError {
  std::string factor;  // "R3 (factor 1)"
  double rms = 0.0;
  double max = 0.0;
};
std::vector<FactorError> reproduction_error(const Reproduction& r, ConstMatrixRef truth);

// The reproduction as CSV (a header; per input its coordinates, the mean's, then the covariance
// row-major as cov_i_j, then when tracked the controller's state track_*, velocity vel_* and
// control ctl_* (none at the last step)) and as JSON ({"manifold", "inputs", "output", "steps":
// [{"input", "mean", "covariance", "iterations", "converged"}], and when tracked "track":
// {"states", "velocities", "controls", "cost", "iterations", "converged"}}); every number in
// the shortest form that reads back to the same double.
std::string reproduction_csv(const Reproduction& r);
json::Value reproduction_json(const Reproduction& r);

}  // namespace riemlab::learn
