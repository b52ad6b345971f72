// What the factor kernels accept (Table I): the tolerances of a point of a sphere, of the cut
// locus and of a point of SPD(n), and the check of a tangent vector. docs/conventions.md lists
// them.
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

// A point x of SPD(n) is accepted when it is symmetric within this tolerance, relative to its
// diagonal: |x_ij - x_ji| <= kSpdSymmetryTolerance sqrt(x_ii x_jj) for every i < j (a measure that
// does not change when x is scaled, or congruent by a diagonal, so that badly scaled matrices are
// judged as well as others), and positive definite; its symmetric part (x + x^T) / 2 is then
// used. Beyond it the engine raises DomainError naming the entries.
inline constexpr double kSpdSymmetryTolerance = 1e-6;

// Exp_g(v) needs a finite v: a NaN or infinite tangent vector raises DomainError naming it
// (never a silent NaN point).
template <class Derived>
void check_tangent(const Eigen::MatrixBase<Derived>& v, std::string_view context) {
  if (!v.allFinite())
    throw DomainError(std::string(context) + ": tangent vector " + format(v) + " is not finite");
}

}  // namespace riemlab
