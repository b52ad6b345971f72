#include "scenes/json_fields.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenes/scene_limits.hpp"
#include "engine/errors.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::scenes {
namespace {
template <class Names>
std::string list(const Names& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}
// A number for messages: short, and exact enough to recognise what was written.
std::string shown(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

}  // namespace

void fail(const json::Value& at, const std::string& message) {
  throw SceneFileError(at.path() + ": " + message);
}

void check_members(const json::Value& object, std::initializer_list<std::string_view> allowed) {
  check_members(object, std::vector<std::string_view>(allowed));
}

void check_members(const json::Value& object, const std::vector<std::string_view>& allowed) {
  if (!object.is_object()) fail(object, "expected an object");
  for (const auto& [name, value] : object.as_object()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || a == name;
    if (!known) fail(object, "unknown field '" + name + "' (known fields: " + list(allowed) + ")");
  }
}

Eigen::Vector3d read_vec3(const json::Value& v) {
  const std::vector<double> x = v.numbers(3);
  return {x[0], x[1], x[2]};
}

Eigen::Vector2d read_vec2(const json::Value& v) {
  const std::vector<double> x = v.numbers(2);
  return {x[0], x[1]};
}

Eigen::Vector3d read_unit_vector(const json::Value& v) {
  const Eigen::Vector3d x = read_vec3(v);
  const double n = x.norm();
  if (!(std::abs(n - 1.0) <= 1e-6)) {
    fail(v, "expected a point of the unit sphere S^2 (norm 1 within 1e-6), its norm is " +
                std::to_string(n));
  }
  return x / n;
}

template <int N>
Eigen::Matrix<double, N, N> read_square(const json::Value& v) {
  const auto rows = v.matrix();
  if (rows.size() != static_cast<std::size_t>(N) || rows[0].size() != static_cast<std::size_t>(N)) {
    fail(v, "expected a " + std::to_string(N) + "x" + std::to_string(N) + " matrix");
  }
  Eigen::Matrix<double, N, N> m;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) m(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return m;
}
template Eigen::Matrix<double, 2, 2> read_square<2>(const json::Value&);
template Eigen::Matrix<double, 3, 3> read_square<3>(const json::Value&);

render::Color read_color(const json::Value& v) {
  if (v.is_string()) {
    const std::string& s = v.as_string();
    const bool ok = (s.size() == 7 || s.size() == 9) && s[0] == '#' &&
                    s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
    if (!ok) fail(v, "expected a colour \"#rrggbb\" or \"#rrggbbaa\", got \"" + s + "\"");
    render::Color c(0, 0, 0, 1);
    for (std::size_t i = 0; 1 + 2 * i < s.size(); ++i) {
      c[static_cast<int>(i)] =
          static_cast<float>(std::strtol(s.substr(1 + 2 * i, 2).c_str(), nullptr, 16)) / 255.0f;
    }
    return c;
  }
  const std::vector<double> x = v.numbers();
  if (x.size() != 3 && x.size() != 4) fail(v, "expected a colour [r, g, b] or [r, g, b, a]");
  render::Color c(0, 0, 0, 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= 0.0 && x[i] <= 1.0)) fail(v, "colour channels must lie in [0, 1]");
    c[static_cast<int>(i)] = static_cast<float>(x[i]);
  }
  return c;
}

double read_positive(const json::Value& v) {
  const double x = v.number();
  if (!(x > 0.0) || !std::isfinite(x)) fail(v, "expected a positive number, got " + std::to_string(x));
  return x;
}

double read_number_in(const json::Value& v, double low, double high) {
  const double x = v.number();
  if (!(x >= low && x <= high)) {
    fail(v, "expected a number in [" + shown(low) + ", " + shown(high) + "], got " + shown(x));
  }
  return x;
}

double read_positive_at_most(const json::Value& v, double high) {
  const double x = v.number();
  if (!(x > 0.0 && x <= high)) {
    fail(v, "expected a number in (0, " + shown(high) + "], got " + shown(x));
  }
  return x;
}

int read_integer_in(const json::Value& v, int low, int high) {
  const double x = v.number();
  if (!(x >= low && x <= high) || std::floor(x) != x) {
    fail(v, "expected an integer in [" + std::to_string(low) + ", " + std::to_string(high) +
                "], got " + shown(x));
  }
  return static_cast<int>(x);
}

Eigen::Vector3d read_position(const json::Value& v) {
  const Eigen::Vector3d x = read_vec3(v);
  if (!(x.cwiseAbs().maxCoeff() <= render::kMaxWorldCoordinate)) {
    fail(v, "expected coordinates within +-" + shown(render::kMaxWorldCoordinate) + ", got " +
                format(x));
  }
  return x;
}

Eigen::Vector2d read_pixel(const json::Value& v) {
  const Eigen::Vector2d x = read_vec2(v);
  if (!(x.cwiseAbs().maxCoeff() <= render::kMaxPixelCoordinate)) {
    fail(v, "expected pixel coordinates within +-" + shown(render::kMaxPixelCoordinate) +
                ", got " + format(x));
  }
  return x;
}

Eigen::Vector2d read_range(const json::Value& v) {
  const Eigen::Vector2d r = read_vec2(v);
  if (!(r[1] > r[0])) fail(v, "expected [low, high] with low < high");
  if (!render::drawable_range(r[0], r[1])) {
    // (appended in steps: GCC 12 warns -Wrestrict on "[" + std::string)
    std::string message = "[";
    message += shown(r[0]) + ", " + shown(r[1]) + "] cannot be drawn: it needs |low|, |high| <= " +
               shown(render::kMaxRangeMagnitude) + " and, in float precision, high - low >= " +
               shown(render::kMinRangeSpan) + " and >= " + shown(render::kMinRelativeSpan) +
               " x max(|low|, |high|)";
    fail(v, message);
  }
  return r;
}

std::string read_text(const json::Value& v) {
  std::string s = v.string();
  if (s.size() > static_cast<std::size_t>(render::kMaxTextBytes)) {
    fail(v, "a text of " + std::to_string(s.size()) + " bytes, at most " +
                std::to_string(render::kMaxTextBytes));
  }
  return s;
}

const json::Value::Array& read_array(const json::Value& v, long long limit) {
  const json::Value::Array& items = v.as_array();
  if (static_cast<long long>(items.size()) > limit) {
    fail(v, std::to_string(items.size()) + " elements, at most " + std::to_string(limit));
  }
  return items;
}

Eigen::MatrixXd read_matrix(const json::Value& v, int rows, int cols) {
  const std::vector<std::vector<double>> m = v.matrix();
  const std::size_t got_cols = m.empty() ? 0 : m.front().size();
  if (m.size() != static_cast<std::size_t>(rows) || got_cols != static_cast<std::size_t>(cols)) {
    throw json::TypeError(v.path() + ": expected a " + std::to_string(rows) + " x " +
                          std::to_string(cols) + " matrix (rows of numbers), got " +
                          (m.empty() ? std::string("no rows")
                                     : std::to_string(m.size()) + " x " + std::to_string(got_cols)));
  }
  Eigen::MatrixXd out(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) out(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return out;
}

Eigen::MatrixXd read_covariance(const json::Value& v, int d, std::string_view what) {
  std::string context = v.path();
  if (!what.empty()) context += ": " + std::string(what);
  const Eigen::MatrixXd sigma = checked_covariance(read_matrix(v, d, d), context);
  const Eigen::VectorXd eigenvalues = symmetric_eigen<Eigen::Dynamic>(sigma).values;
  if (!(eigenvalues.minCoeff() >= kMinVariance && eigenvalues.maxCoeff() <= kMaxVariance)) {
    throw CovarianceError(context + ": covariance " + format(sigma) + " has eigenvalues " +
                          format(eigenvalues) + ", outside [" + shown(kMinVariance) + ", " +
                          shown(kMaxVariance) + "]");
  }
  return sigma;
}

int read_choice(const json::Value& v, std::initializer_list<std::string_view> choices) {
  const std::string s = v.string();
  int i = 0;
  for (std::string_view c : choices) {
    if (c == s) return i;
    ++i;
  }
  fail(v, "unknown value \"" + s + "\" (expected one of: " + list(choices) + ")");
}

}  // namespace riemlab::scenes
