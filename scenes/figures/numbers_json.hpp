// The numbers a figure shows, as JSON values: vectors as arrays, matrices as rows, a Gaussian as
// {"mean", "covariance"}, a Gauss-Newton report as {"iterations", "final_step", "converged",
// "steps"}. Written beside each picture as NAME.json.
#pragma once

#include <Eigen/Core>

#include "engine/typed/gaussian.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/io/json.hpp"

namespace riemlab::figures {

template <class Derived>
json::Value to_json(const Eigen::MatrixBase<Derived>& m) {
  json::Value::Array out;
  if (m.cols() == 1) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) out.emplace_back(static_cast<double>(m(i, 0)));
    return json::Value(std::move(out));
  }
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json::Value::Array row;
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.emplace_back(static_cast<double>(m(i, j)));
    out.emplace_back(std::move(row));
  }
  return json::Value(std::move(out));
}

template <StaticManifold M>
json::Value to_json(const Gaussian<M>& g) {
  json::Value out;
  out.set("mean", to_json(g.mean()));
  out.set("covariance", to_json(g.covariance()));
  return out;
}

json::Value to_json(const ConvergenceReport& report);

}  // namespace riemlab::figures
