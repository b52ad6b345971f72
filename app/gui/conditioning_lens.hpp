// The explorer's own look at a conditioning scene (Fig. 9: a joint Gaussian on R x S^2, paper
// eqs. 16-18): the curve of conditioned means N(x | t) over the figure's t range with parallel
// transport on or off (the switch the user flips), and the conditional at one chosen input t,
// which the teaching mode steps through one Gauss-Newton iteration at a time.
#pragma once

#include <optional>

#include "app/gui/teaching.hpp"
#include "engine/typed/condition.hpp"
#include "engine/io/json.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "render/scene.hpp"

namespace riemlab::gui {

using TimeSphere = Product<R1, S2>;

class ConditioningLens {
 public:
  // The lens on `joint` conditioned at `steps` inputs over [t_min, t_max] (clamped to 3-200),
  // and at t (clamped to the range).
  ConditioningLens(Gaussian<TimeSphere> joint, double t_min, double t_max, int steps,
                   bool parallel_transport, double t);

  bool parallel_transport() const { return parallel_transport_; }
  double t() const { return t_; }
  double t_min() const { return t_min_; }
  double t_max() const { return t_max_; }

  // The curve (orange, on top of the figure's) and the conditional at t (mean and 1-sigma).
  void draw(render::Scene& scene) const;
  // {"parallel_transport", "t", "curve": [{t, mean | error, iterations, converged}], "at_t"}.
  json::Value numbers() const;
  // Gauss-Newton for N(x | t) from the output's marginal mean.
  TeachingStepper stepper() const;

 private:
  struct Point {
    double t = 0.0;
    std::optional<Eigen::Vector3d> mean;
    ConvergenceReport report;
    std::string error;
  };
  ConditioningLens(Gaussian<TimeSphere> joint, bool transport, double t, double t_min,
                   double t_max, int steps);
  Point condition_at(double t) const;

  Gaussian<TimeSphere> joint_;
  bool parallel_transport_;
  double t_, t_min_, t_max_;
  std::vector<Point> curve_;
  Point at_t_;
  std::optional<Gaussian<S2>> conditional_;  // at t, if the loop gave a valid one
};

}  // namespace riemlab::gui
