#include "app/gui/figure_parameters.hpp"

#include <cmath>
#include <string_view>

#include "scenes/figures/config_reader.hpp"

namespace riemlab::gui {
namespace {

constexpr const char* kPointKeys[] = {"initial", "g",     "h",         "b",      "point",
                                      "start",   "x",     "new_start", "new_end"};

bool is_numbers(const json::Value& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const json::Value& e : v.as_array()) {
    if (!e.is_number()) return false;
  }
  return true;
}

bool is_matrix(const json::Value& v, std::size_t n) {
  if (!v.is_array() || v.size() != n) return false;
  for (const json::Value& row : v.as_array()) {
    if (!is_numbers(row, n)) return false;
  }
  return true;
}

bool is_point_key(std::string_view key) {
  for (const char* k : kPointKeys) {
    if (key == k) return true;
  }
  return false;
}

JsonPath child(const JsonPath& parent, std::variant<std::string, std::size_t> step) {
  JsonPath p = parent;
  p.steps.push_back(std::move(step));
  return p;
}

// The members of one object of the parameters, then its children.
void walk(const json::Value& v, const JsonPath& path, FigureParameters& out) {
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v.at(i).is_object()) walk(v.at(i), child(path, i), out);
    }
    return;
  }
  if (!v.is_object()) return;
  const json::Value* mean = v.find("mean");
  const json::Value* cov = v.find("covariance");
  // An S^2 Gaussian; any other mean (R x S^2's {"t", "x"} of Fig. 9) is walked for its points.
  const bool gaussian = mean && cov && is_numbers(*mean, 3) && is_matrix(*cov, 2);
  if (gaussian) {
    out.gaussians.push_back(
        {child(path, std::string("mean")), child(path, std::string("covariance"))});
  }
  for (const auto& [key, member] : v.as_object()) {
    if (gaussian && (key == "mean" || key == "covariance")) continue;
    if (member.is_bool()) out.switches.push_back(child(path, key));
    if (is_point_key(key) && is_numbers(member, 3)) out.points.push_back(child(path, key));
    if (key == "starts" && member.is_array()) {
      for (std::size_t i = 0; i < member.size(); ++i) {
        if (is_numbers(member.at(i), 3)) out.points.push_back(child(child(path, key), i));
      }
      continue;
    }
    walk(member, child(path, key), out);
  }
}

// x rounded to 1 / scale.
double rounded(double x, double scale) { return std::round(x * scale) / scale; }

}  // namespace

FigureParameters find_parameters(const json::Value& config) {
  FigureParameters out;
  const JsonPath root{{std::string("parameters")}};
  const json::Value* parameters = config.find("parameters");
  if (parameters == nullptr || !parameters->is_object()) return out;
  for (const auto& [key, v] : parameters->as_object()) {
    if (v.is_number()) out.scalars.push_back(child(root, key));
  }
  walk(*parameters, root, out);
  return out;
}

Eigen::Vector3d point_at(const json::Value& config, const JsonPath& path) {
  return figures::read_sphere_point(value_at(config, path));
}

void set_point(json::Value& config, const JsonPath& path, const Eigen::Vector3d& x) {
  const Eigen::Vector3d u = x.normalized();
  value_at(config, path) =
      json::Value::Array{rounded(u.x(), 1e6), rounded(u.y(), 1e6), rounded(u.z(), 1e6)};
}

Eigen::Matrix2d matrix_at(const json::Value& config, const JsonPath& path) {
  const std::vector<std::vector<double>> m = value_at(config, path).matrix();
  Eigen::Matrix2d out;
  out << m[0][0], m[0][1], m[1][0], m[1][1];
  return out;
}

void set_matrix(json::Value& config, const JsonPath& path, const Eigen::Matrix2d& m) {
  const auto r = [](double x) { return rounded(x, 1e12); };
  value_at(config, path) = json::Value::Array{json::Value::Array{r(m(0, 0)), r(m(0, 1))},
                                              json::Value::Array{r(m(1, 0)), r(m(1, 1))}};
}

}  // namespace riemlab::gui
