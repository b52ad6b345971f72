// Teaching mode: Gauss-Newton on S^2 one iteration at a time (paper eqs. 8-11; Table II), for a
// product (eqs. 12-15), a conditioning (16-18) or an MLE (7). Each step shows Delta on the
// tangent plane at the current estimate and the new estimate Exp_mu(Delta) on the sphere.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/scene.hpp"

namespace riemlab::gui {

// One Gauss-Newton iteration: from the estimate `from`, the step Delta (coordinates in the
// tangent basis at `from`, R_e^from B2) and the new estimate `to` = Exp_from(Delta).
struct TeachingStep {
  Eigen::Vector3d from;
  Eigen::Vector2d delta;
  Eigen::Vector3d to;
  double norm = 0.0;  // |Delta|
};

class TeachingStepper {
 public:
  // `one_iteration` runs one Gauss-Newton iteration of the operation from an estimate and returns
  // the new estimate (the engine's operation with max_iterations = 1, initial = the estimate,
  // throw_if_not_converged = false).
  TeachingStepper(std::string operation, Eigen::Vector3d initial,
                  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> one_iteration);

  const std::string& operation() const { return operation_; }
  const Eigen::Vector3d& estimate() const { return estimate_; }
  const std::vector<TeachingStep>& steps() const { return steps_; }
  bool converged(double tolerance = 1e-10) const {
    return !steps_.empty() && steps_.back().norm < tolerance;
  }

  const TeachingStep& step();  // one more iteration; throws what the engine throws
  void restart();              // back to the initial estimate, no steps

 private:
  std::string operation_;
  Eigen::Vector3d initial_;
  Eigen::Vector3d estimate_;
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> one_iteration_;
  std::vector<TeachingStep> steps_;
};

// Adds the steps to a scene: per step the tangent plane at the estimate, Delta drawn on it as an
// arrow, the geodesic to the new estimate, and numbered markers of the estimates.
void draw_teaching_steps(const TeachingStepper& stepper, render::Scene& scene);

}  // namespace riemlab::gui
