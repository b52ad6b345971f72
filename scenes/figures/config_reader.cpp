#include "scenes/figures/config_reader.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "scenes/camera_json.hpp"
#include "engine/errors.hpp"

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
