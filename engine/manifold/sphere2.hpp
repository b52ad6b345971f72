// The sphere S^2 (Table I, second column; docs/conventions.md).
//
// A point is a unit vector (x, y, z); the origin e is the north pole (0, 0, 1). The tangent basis
// at g is R_e^g B2 (eq. 5), with R_e^g the minimal rotation taking e to g (Rodrigues about the axis
// (-g_y, g_x, 0) by the angle between e and g). At the south pole, where the minimal rotation is
// not unique, R_e^{-e} is the rotation by pi about the x axis, diag(1, -1, -1).
// The maps that multiply 3 x 3 matrices are compiled once, in sphere2.cpp: defined here they cost
// every translation unit that includes the engine about 2 s of Eigen instantiation
// (docs/development.md, "Build time"). The small ones stay inline.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "engine/errors.hpp"
#include "engine/manifold/point_checks.hpp"
#include "engine/manifold/trigonometry.hpp"

namespace riemlab {

struct Sphere2 {
  static constexpr int kDim = 2;
  static constexpr int kAmbientDim = 3;
  using Point = Eigen::Vector3d;
  using Tangent = Eigen::Vector2d;
  using Matrix = Eigen::Matrix2d;
  using Rotation = Eigen::Matrix3d;
  using Basis = Eigen::Matrix<double, 3, 2>;

  static std::string name() { return "S2"; }

  // |(x, y)| = sqrt(x^2 + y^2). std::hypot (about 20 ns in glibc) guards the squares against
  // overflow and underflow, which cannot matter when the computed x^2 + y^2 lies in
  // [2^-900, 2^900]: the larger square is then a normal number (rounded to 0.5 ulp), an underflow of
  // the smaller one changes the sum by at most 2^-1074, far below its last place (2^-953), and
  // nothing overflows. The plain formula is then within 2 ulp (2.2e-16 relative) of the exact norm.
  // Outside that range (only within 1e-135 of a pole for a point of S^2, or for points far off the
  // sphere), and for NaN, std::hypot keeps the exact behaviour of tiny and huge arguments.
  static double planar_norm(double x, double y) {
    const double s2 = x * x + y * y;
    if (s2 >= 0x1p-900 && s2 <= 0x1p900) return std::sqrt(s2);
    return std::hypot(x, y);
  }
  static Point origin() { return Point(0.0, 0.0, 1.0); }

  // R_e^g: the minimal rotation taking e to g. Its third column is g, its first two columns the
  // tangent basis at g.
  static Rotation rotation_from_origin(const Point& g);

  // The tangent basis at g, R_e^g B2 (eq. 5): tangent coordinates v map to the ambient vector B v.
  static Basis tangent_basis(const Point& g);

  // Exp_e(v) = (sin|v| v/|v|, cos|v|) (Table I).
  static Point exp_e(const Tangent& v) {
    const double n = v.norm();
    const trig::SinCos sc = trig::sin_cos(n);
    const double sinc = n < 1e-6 ? 1.0 - n * n / 6.0 : sc.sin / n;
    return Point(sinc * v.x(), sinc * v.y(), sc.cos);
  }

  // Log_e(x) = acos(x_z) (x_x, x_y)/|(x_x, x_y)| (Table I), with the angle as atan2 for accuracy
  // (trig::upper_angle: atan2 for s >= 0, within 7e-16 relative).
  static Tangent log_e(const Point& x) {
    const double s = planar_norm(x.x(), x.y());
    if (s == 0.0 && x.z() > 0.0) return Tangent::Zero();
    if (s <= kCutLocusTolerance && x.z() < 0.0) throw_at_cut_locus(x);
    const double scale = trig::upper_angle(s, x.z()) / s;
    return Tangent(scale * x.x(), scale * x.y());
  }

  // Exp_g(v) = R_e^g Exp_e(v) (eq. 1).
  static Point exp(const Point& g, const Tangent& v);

  // Log_g(x) = Log_e(R_e^g^T x) (eq. 2).
  static Tangent log(const Point& g, const Point& x);

  // A_g^h(p) = R_e^h R_e^g^T p (Table I): p keeps its position relative to the base point.
  static Point action(const Point& g, const Point& h, const Point& p);

  // Parallel transport T_g -> T_h along the geodesic, in tangent coordinates (eqs. 3-4):
  //   R = B2^T R_e^h^T R_par R_e^g B2,  R_par = I - sin(m) g u^T + (cos(m) - 1) u u^T,
  // with m = |Log_g(h)| and u the unit direction of Log_g(h) in ambient coordinates.
  static Matrix transport(const Point& g, const Point& h);

  // Geodesic distance |Log_g(h)|, defined everywhere (also at the antipode, where it is pi).
  static double distance(const Point& g, const Point& h) {
    return trig::upper_angle(g.cross(h).norm(), g.dot(h));
  }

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
  // The DomainErrors of log_e and check_point, out of line (their messages format the point).
  [[noreturn]] static void throw_at_cut_locus(const Point& x);
  [[noreturn]] static void throw_not_a_point(const Point& x, double norm, std::string_view context);
};

using S2 = Sphere2;

}  // namespace riemlab
