// Euclidean space R^d (Table I, first column): origin 0, Exp_g(v) = g + v, Log_g(x) = x - g,
// A_g^h(p) = p - g + h, parallel transport the identity.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "engine/errors.hpp"
#include "engine/manifold/point_checks.hpp"

namespace riemlab {

template <int D>
struct Euclidean {
  static_assert(D >= 1, "Euclidean<D> needs D >= 1");
  static constexpr int kDim = D;
  static constexpr int kAmbientDim = D;
  using Point = Eigen::Matrix<double, D, 1>;
  using Tangent = Eigen::Matrix<double, D, 1>;
  using Matrix = Eigen::Matrix<double, D, D>;

  static std::string name() {
    std::string n = "R";  // (not "R" + to_string: GCC 12 warns -Wrestrict falsely on that)
    n += std::to_string(D);
    return n;
  }
  static Point origin() { return Point::Zero(); }

  static Point exp(const Point& g, const Tangent& v) {
    check_point(g, "Exp_g: base point g");
    check_tangent(v, "Exp_g");
    return g + v;
  }
  static Tangent log(const Point& g, const Point& x) {
    check_point(g, "Log_g: base point g");
    check_point(x, "Log_g: argument x");
    return x - g;
  }
  static Point action(const Point& g, const Point& h, const Point& p) { return p - g + h; }
  static Matrix transport(const Point&, const Point&) { return Matrix::Identity(); }
  static double distance(const Point& g, const Point& h) { return (h - g).norm(); }
  static Point project(const Point& x) { return x; }

  static void check_point(const Point& x, std::string_view context) {
    if (!x.allFinite())
      throw DomainError(std::string(context) + ": point " + format(x) + " of " + name() +
                        " is not finite");
  }
};

using R1 = Euclidean<1>;
using R2 = Euclidean<2>;
using R3 = Euclidean<3>;

}  // namespace riemlab
