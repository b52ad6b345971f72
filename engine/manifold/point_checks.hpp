// What the factor kernels accept (Table I): the tolerances of a point of a sphere and of the cut
// locus, and the check of a tangent vector. docs/conventions.md lists them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "engine/errors.hpp"

namespace riemlab {

// A point of a sphere is accepted when its norm is 1 within this tolerance; beyond it the engine
// raises DomainError. Points within it are used as given (entry points such as Gaussian and mle
// normalise them first).
inline constexpr double kPointTolerance = 1e-6;

// Log_g(x) on S^2 is undefined at the antipode x = -g (every direction is a shortest geodesic).
// The engine raises DomainError when x is within this angle (radians) of -g.
inline constexpr double kCutLocusTolerance = 1e-12;

// Exp_g(v) needs a finite v: a NaN or infinite tangent vector raises DomainError naming it
// (never a silent NaN point).
template <class Derived>
void check_tangent(const Eigen::MatrixBase<Derived>& v, std::string_view context) {
  if (!v.allFinite())
    throw DomainError(std::string(context) + ": tangent vector " + format(v) + " is not finite");
}

}  // namespace riemlab
