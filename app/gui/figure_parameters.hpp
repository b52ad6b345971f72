// What the explorer can change in a figure: the fields its typed parameters declare
// (scenes/figures/figure_parameters.hpp), collected by kind as pointers into the parameters,
// valid while the parameters live and no other visit runs. The points, Gaussians and switches
// are changed in place (a drag); a number is changed through the file (FigureModel::edit).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/gui/json_path.hpp"
#include "engine/io/json.hpp"
#include "scenes/figures/figure_parameters.hpp"

namespace riemlab::gui {

struct FigureFields {
  struct Point {
    std::string path;  // "parameters.g"
    Eigen::Vector3d* x;
  };
  struct Gaussian {
    std::string path;  // "parameters.gaussians[0]": its mean at path + ".mean"
    Eigen::Vector3d* mean;
    Eigen::Matrix2d* covariance;
    std::string mean_path() const { return path + ".mean"; }
    std::string covariance_path() const { return path + ".covariance"; }
  };
  struct Toggle {
    std::string path;
    bool* on;
    std::string key() const { return path.substr(path.rfind('.') + 1); }  // "leave_out"
  };
  struct Scalar {
    std::string path;
    double value;
  };
  // What the figure is about, as it declares it (plain numbers: collecting the fields, which
  // handles() does every frame, makes no Gaussian).
  struct ProductOf {
    std::vector<Eigen::Vector3d> means;
    std::vector<Eigen::Matrix2d> covariances;
    Eigen::Vector3d initial;
  };
  struct Conditioning {
    double t;            // the joint's mean (t, x)
    Eigen::Vector3d x;
    Eigen::Matrix3d covariance;
    double t_min, t_max;
    int steps;
  };

  std::vector<Gaussian> gaussians;
  std::vector<Point> points;
  std::vector<Toggle> toggles;
  std::vector<Scalar> scalars;
  std::optional<ProductOf> product;            // Fig. 3
  std::optional<Conditioning> conditioning;   // Fig. 9
};

FigureFields fields_of(figures::FigureParameters& parameters);

// The value at `path` ("parameters.initial"), its last member created (null) if its object lacks
// it; throws json::TypeError for any other step that does not exist.
json::Value& member_at(json::Value& config, const std::string& path);

// Writes x / |x| at `path` in a scene file, rounded to 1e-6 (what a user would type), creating a
// missing last member (a default the file did not write).
void write_point(json::Value& config, const std::string& path, const Eigen::Vector3d& x);
// Writes m rounded to 1e-12 (a clamped standard deviation of 1e-3 has a variance of 1e-6).
void write_matrix(json::Value& config, const std::string& path, const Eigen::Matrix2d& m);
void write_bool(json::Value& config, const std::string& path, bool on);

}  // namespace riemlab::gui
