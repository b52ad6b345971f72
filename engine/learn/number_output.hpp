// How the learn layer writes numbers: the shortest decimal text that reads back to the same
// double (CSV cells), and vectors and matrices as JSON arrays (model and reproduction files).
#pragma once

#include <string>

#include "engine/io/json.hpp"
#include "engine/io/json_text.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab::learn {

inline std::string shortest(double x) { return json::text::format_number(x); }

inline json::Value array_of(ConstVectorRef v) {
  json::Value a = json::Value::Array{};
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// The rows of m, each an array.
inline json::Value rows_of(ConstMatrixRef m) {
  json::Value a = json::Value::Array{};
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(array_of(m.row(i).transpose()));
  return a;
}

}  // namespace riemlab::learn
