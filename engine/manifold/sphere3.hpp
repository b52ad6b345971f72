// The 3-sphere S^3 of unit quaternions (Table I, third column; docs/conventions.md).
//
// A point is a unit quaternion q = (w, x, y, z), w first, with the Hamilton product; the origin
// is the identity (1, 0, 0, 0). q and -q are the same rotation, and the logarithm respects that:
// Log_e uses the modified arccosine acos* of footnote 2, so Log_g(q) = Log_g(-q). A tangent vector
// v has |v| = half the rotation angle. The tangent basis at g is Q_g B3 (eq. 5), Q_g the matrix of
// left multiplication by g.
// The matrix maps (Q_g, the tangent basis, transport) are compiled once, in sphere3.cpp, as
// sphere2.hpp's are; the quaternion arithmetic stays inline.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "engine/errors.hpp"
#include "engine/manifold/point_checks.hpp"

namespace riemlab {

struct UnitQuaternion {
  static constexpr int kDim = 3;
  static constexpr int kAmbientDim = 4;
  using Point = Eigen::Vector4d;  // (w, x, y, z)
  using Tangent = Eigen::Vector3d;
  using Matrix = Eigen::Matrix3d;
  using Basis = Eigen::Matrix<double, 4, 3>;

  static std::string name() { return "S3"; }
  static Point origin() { return Point(1.0, 0.0, 0.0, 0.0); }

  // The Hamilton product a * b, w first.
  static Point multiply(const Point& a, const Point& b) {
    return Point(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                 a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                 a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                 a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
  }

  // The inverse of a unit quaternion: its conjugate.
  static Point inverse(const Point& q) { return Point(q[0], -q[1], -q[2], -q[3]); }

  // Q_g: the matrix of left multiplication, g * p = Q_g p.
  static Eigen::Matrix4d left_matrix(const Point& g);

  // The tangent basis at g, Q_g B3 (eq. 5).
  static Basis tangent_basis(const Point& g);

  // Exp_e(v) = (cos|v|, sin|v| v/|v|) (Table I).
  static Point exp_e(const Tangent& v) {
    const double n = v.norm();
    const double sinc = n < 1e-6 ? 1.0 - n * n / 6.0 : std::sin(n) / n;
    return Point(std::cos(n), sinc * v[0], sinc * v[1], sinc * v[2]);
  }

  // Log_e(q) = acos*(w) q_vec/|q_vec| (Table I, footnote 2), acos*(w) = acos(w) - pi for w < 0:
  // for w < 0 this is the logarithm of -q, the same rotation. The angle is computed as an atan2.
  static Tangent log_e(const Point& q) {
    const Tangent vec = q.tail<3>();
    const double s = vec.norm();
    if (s == 0.0) return Tangent::Zero();  // q = +-1, the identity rotation
    const double w = q[0];
    const double angle = w < 0.0 ? -std::atan2(s, -w) : std::atan2(s, w);
    return (angle / s) * vec;
  }

  // Exp_g(v) = g * Exp_e(v) (eq. 1).
  static Point exp(const Point& g, const Tangent& v) {
    check_point(g, "S3 Exp_g: base point g");
    check_tangent(v, "S3 Exp_g");
    return multiply(g, exp_e(v));
  }

  // Log_g(q) = Log_e(g^-1 * q) (eq. 2).
  static Tangent log(const Point& g, const Point& q) {
    check_point(g, "S3 Log_g: base point g");
    check_point(q, "S3 Log_g: argument q");
    return log_e(multiply(inverse(g), q));
  }

  // A_g^h(p) = h * g^-1 * p (docs/conventions.md: the form consistent with eq. 1).
  static Point action(const Point& g, const Point& h, const Point& p) {
    check_point(p, "S3 action: point p");
    return multiply(h, multiply(inverse(g), p));
  }

  // Parallel transport T_g -> T_h in tangent coordinates (eqs. 3-4):
  //   R = B3^T Q_h^T R_par Q_g B3,  R_par = I - sin(m) g u^T + (cos(m) - 1) u u^T.
  // When dot(g, h) < 0 the acos* logarithm aims the geodesic at -h; the transported vectors then
  // live at -h, whose basis is -Q_h B3, so R is computed against -h (docs/conventions.md: the
  // printed eq. (4) would give -R, an improper matrix).
  static Matrix transport(const Point& g, const Point& h);

  // Geodesic distance |Log_g(h)|, in [0, pi/2]: half the angle of the relative rotation.
  static double distance(const Point& g, const Point& h) { return log(g, h).norm(); }

  // The nearest point: x / |x|; a point already of unit norm to rounding (within 4 ulp of 1) is
  // returned as it is, so that projecting is idempotent, bit for bit (a model saved and loaded
  // keeps its means).
  static Point project(const Point& x) {
    const double n = x.norm();
    if (n == 0.0 || std::abs(n - 1.0) <= 4.0 * std::numeric_limits<double>::epsilon()) return x;
    return x / n;
  }

  static void check_point(const Point& x, std::string_view context) {
    const double n = x.norm();
    if (!(std::abs(n - 1.0) <= kPointTolerance)) throw_not_a_point(x, n, context);
  }

 private:
  // check_point's DomainError, out of line (its message formats the point).
  [[noreturn]] static void throw_not_a_point(const Point& x, double norm, std::string_view context);
};

using S3 = UnitQuaternion;

}  // namespace riemlab
