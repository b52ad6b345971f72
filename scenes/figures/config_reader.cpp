#include "scenes/figures/config_reader.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "scenes/camera_json.hpp"
#include "scenes/scene_limits.hpp"
#include "engine/errors.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::figures {

Eigen::VectorXd read_vector(const json::Value& v, int size) {
  const std::vector<double> x = v.numbers(static_cast<std::size_t>(size));
  return Eigen::Map<const Eigen::VectorXd>(x.data(), size);
}

Eigen::Vector3d read_sphere_point(const json::Value& v) {
  const Eigen::Vector3d x = read_vector(v, 3);
  const double n = x.norm();
  if (!std::isfinite(n) || !(n > 1e-9))
    throw DomainError(v.path() + ": " + format(x) +
                      " is not a direction: a point of S2 is written as a non-zero 3-vector");
  return x / n;
}

Eigen::MatrixXd read_matrix(const json::Value& v, int rows, int cols) {
  const std::vector<std::vector<double>> m = v.matrix();
  const std::size_t got_cols = m.empty() ? 0 : m.front().size();
  if (m.size() != static_cast<std::size_t>(rows) || got_cols != static_cast<std::size_t>(cols))
    throw json::TypeError(v.path() + ": expected a " + std::to_string(rows) + " x " +
                          std::to_string(cols) + " matrix (rows of numbers), got " +
                          (m.empty() ? std::string("no rows")
                                     : std::to_string(m.size()) + " x " + std::to_string(got_cols)));
  Eigen::MatrixXd out(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) out(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return out;
}

Eigen::MatrixXd read_covariance(const json::Value& v, int d) {
  const Eigen::MatrixXd sigma = checked_covariance(Eigen::MatrixXd(read_matrix(v, d, d)), v.path());
  // Drawn (heatmaps, ellipses) in float: see scenes::kMinVariance.
  const Eigen::VectorXd eigenvalues = symmetric_eigen<Eigen::Dynamic>(sigma).values;
  if (!(eigenvalues.minCoeff() >= scenes::kMinVariance && eigenvalues.maxCoeff() <= scenes::kMaxVariance))
    throw CovarianceError(v.path() + ": covariance " + format(sigma) + " has eigenvalues " +
                          format(eigenvalues) + ", outside [" + format(scenes::kMinVariance) + ", " +
                          format(scenes::kMaxVariance) + "]");
  return sigma;
}

double read_number_in(const json::Value& v, double low, double high) {
  const double x = v.number();
  if (!(x >= low && x <= high))
    throw json::TypeError(v.path() + ": " + format(x) + " is outside [" + format(low) + ", " +
                          format(high) + "]");
  return x;
}

int read_integer_in(const json::Value& v, int low, int high) {
  const int n = v.integer();
  if (n < low || n > high)
    throw json::TypeError(v.path() + ": " + std::to_string(n) + " is outside [" +
                          std::to_string(low) + ", " + std::to_string(high) + "]");
  return n;
}

render::Camera read_camera(const json::Value& v) { return scenes::camera_from_json(v); }

}  // namespace riemlab::figures
