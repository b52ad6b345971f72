// A figure's parameters as typed data. Each builder (fig_*.cpp) declares a struct of what its
// scene file's "parameters" say, read once from the file (read_fig3a(config) and so on, in
// figures.hpp), and builds the figure from that struct alone: no JSON is read while building.
// The explorer keeps that struct as its model: a drag changes one of its fields and rebuilds
// (app/gui/figure_model.hpp); the file is read when opened and written when saved.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/io/json.hpp"
#include "render/camera.hpp"
#include "scenes/figures/figure.hpp"

namespace riemlab::figures {

// What every figure reads besides its parameters: its name and its camera(s).
struct FigureHeader {
  std::string name;                      // config["figure"]: "fig3a"
  std::optional<render::Camera> camera;  // config["camera"], for every panel
  std::vector<render::Camera> cameras;   // config["cameras"], one per panel
};

// config["figure"], config["camera"] and config["cameras"] (scenes/camera_json.hpp's format).
FigureHeader read_header(const json::Value& config);

// The fields of a figure's parameters a user changes while looking at it, each with the path it
// was read from ("parameters.gaussians[0]"), and what the figure is about. A struct's visit()
// calls these for its fields; the explorer collects handles with one visitor and moves them with
// another.
class ParameterVisitor {
 public:
  // A point of S^2 (a unit vector).
  virtual void point(const std::string& path, Eigen::Vector3d& x) = 0;
  // A Gaussian on S^2 written {"mean": [x, y, z], "covariance": 2 x 2} at `path`.
  virtual void gaussian(const std::string& path, Eigen::Vector3d& mean, Eigen::Matrix2d& covariance) = 0;
  virtual void toggle(const std::string& path, bool& on) = 0;
  // A number, shown; it is changed through the file (the explorer writes it there and reads the
  // parameters again, so that its bounds are checked as when the file is opened).
  virtual void scalar(const std::string& path, double value) = 0;

  // (What the figure is about, as plain numbers: this header is every figure's, and the engine's
  // Gaussians are not needed to declare them.)
  // A product of the Gaussians N(means[i], covariances[i]) on S^2 from `initial` (Fig. 3: the
  // explorer steps its Gauss-Newton, eqs. 13-15).
  virtual void product(const std::vector<Eigen::Vector3d>& /*means*/,
                       const std::vector<Eigen::Matrix2d>& /*covariances*/,
                       const Eigen::Vector3d& /*initial*/) {}
  // A joint Gaussian on R x S^2 of mean (t, x) and covariance (3 x 3, in the tangent coordinates
  // (t, v1, v2) at the mean) conditioned on t over [t_min, t_max] at `steps` inputs (Fig. 9: the
  // explorer's conditioning lens, eqs. 16-18).
  virtual void conditioning(double /*t*/, const Eigen::Vector3d& /*x*/, const Eigen::Matrix3d& /*covariance*/,
                            double /*t_min*/, double /*t_max*/, int /*steps*/) {}

 protected:
  ~ParameterVisitor() = default;
};

class FigureParameters {
 public:
  virtual ~FigureParameters() = default;
  // The figure (the builder; build_figure in figure_config.hpp frames and checks it).
  virtual Figure build() const = 0;
  virtual void visit(ParameterVisitor& visitor) = 0;
  virtual std::unique_ptr<FigureParameters> clone() const = 0;
};

// The clone of a figure's parameters struct P (struct P final : FigureParametersOf<P> {...}).
template <class P>
class FigureParametersOf : public FigureParameters {
 public:
  std::unique_ptr<FigureParameters> clone() const override {
    return std::make_unique<P>(static_cast<const P&>(*this));
  }
  void visit(ParameterVisitor& /*visitor*/) override {}  // (nothing to change by default)
};

// Reads a figure's configuration (its parsed scene file) into its typed parameters; throws
// json::TypeError, DomainError or CovarianceError naming the path of a bad value.
using FigureReader = std::unique_ptr<FigureParameters> (*)(const json::Value& config);

// "parameters.NAME[index]".
std::string parameter_path(const std::string& name, std::optional<std::size_t> index = std::nullopt);

}  // namespace riemlab::figures
