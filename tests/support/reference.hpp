// Test support: the independent reference numbers in tests/reference/, read at test time,
// and small converters from JSON arrays to Eigen types.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/io/json.hpp"

namespace riemlab::test {

// The parsed files (parsed once, kept for the process). A missing file fails loudly.
const json::Value& manifold_maps();  // manifold_maps.json
const json::Value& statistics();     // statistics.json

// JSON array of numbers -> fixed-size or dynamic vector; length checked.
Eigen::VectorXd to_vector(const json::Value& v);
Eigen::MatrixXd to_matrix(const json::Value& v);

template <int N>
Eigen::Matrix<double, N, 1> vec(const json::Value& v) {
  Eigen::VectorXd x = to_vector(v);
  if (x.size() != N) throw std::runtime_error(v.path() + ": expected " + std::to_string(N) +
                                              " numbers, found " + std::to_string(x.size()));
  return x;
}

template <int N>
Eigen::Matrix<double, N, N> mat(const json::Value& v) {
  Eigen::MatrixXd m = to_matrix(v);
  if (m.rows() != N || m.cols() != N)
    throw std::runtime_error(v.path() + ": expected a " + std::to_string(N) + "x" +
                             std::to_string(N) + " matrix");
  return m;
}

// Path of a file under the project source tree (for assets, goldens).
std::string source_path(const std::string& relative);

}  // namespace riemlab::test
