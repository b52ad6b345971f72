// The sphere S^2 (Table I, second column; docs/conventions.md).
//
// A point is a unit vector (x, y, z); the origin e is the north pole (0, 0, 1). The tangent basis
// at g is R_e^g B2 (eq. 5), with R_e^g the minimal rotation taking e to g (Rodrigues about the axis
// (-g_y, g_x, 0) by the angle between e and g). At the south pole, where the minimal rotation is
// not unique, R_e^{-e} is the rotation by pi about the x axis, diag(1, -1, -1).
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
  static Rotation rotation_from_origin(const Point& g) {
    const double x = g.x(), y = g.y(), z = g.z();
    // sin of the angle between e and g. std::hypot, not planar_norm: R_e^g enters every map and
    // near the cut locus Log_g amplifies a 1-ulp change of R by 1/|sin(angle to -g)|; hypot keeps
    // R bit for bit. Batches compute R once per base point (MapsAt), so its cost does not matter.
    const double s = std::hypot(x, y);
    Rotation r;
    if (s == 0.0) {
      if (z > 0.0) return Rotation::Identity();
      r << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // the south pole: rotation by pi about x
      return r;
    }
    const double ax = -y / s, ay = x / s;  // unit rotation axis (ax, ay, 0)
    // 1 - cos(angle), computed without cancellation near the north pole.
    const double one_minus_c = z > 0.0 ? s * s / (1.0 + z) : 1.0 - z;
    r << z + one_minus_c * ax * ax, one_minus_c * ax * ay, x,  //
        one_minus_c * ax * ay, z + one_minus_c * ay * ay, y,   //
        -x, -y, z;
    return r;
  }

  // The tangent basis at g, R_e^g B2 (eq. 5): tangent coordinates v map to the ambient vector B v.
  static Basis tangent_basis(const Point& g) { return rotation_from_origin(g).leftCols<2>(); }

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
    if (s <= kCutLocusTolerance && x.z() < 0.0)
      throw DomainError("S2 Log: the point " + format(x) +
                        " is the antipode of the base point (the cut locus), where no unique "
                        "logarithm exists");
    const double scale = trig::upper_angle(s, x.z()) / s;
    return Tangent(scale * x.x(), scale * x.y());
  }

  // Exp_g(v) = R_e^g Exp_e(v) (eq. 1).
  static Point exp(const Point& g, const Tangent& v) {
    check_point(g, "S2 Exp_g: base point g");
    check_tangent(v, "S2 Exp_g");
    return rotation_from_origin(g) * exp_e(v);
  }

  // Log_g(x) = Log_e(R_e^g^T x) (eq. 2).
  static Tangent log(const Point& g, const Point& x) {
    check_point(g, "S2 Log_g: base point g");
    check_point(x, "S2 Log_g: argument x");
    const Point y = rotation_from_origin(g).transpose() * x;
    if (y.z() < 0.0 && planar_norm(y.x(), y.y()) <= kCutLocusTolerance)
      throw DomainError("S2 Log_g: x = " + format(x) +
                        " is the antipode of the base point (the cut locus) g = " + format(g) +
                        ", where no unique logarithm exists");
    return log_e(y);
  }

  // A_g^h(p) = R_e^h R_e^g^T p (Table I): p keeps its position relative to the base point.
  static Point action(const Point& g, const Point& h, const Point& p) {
    check_point(p, "S2 action: point p");
    return rotation_from_origin(h) * (rotation_from_origin(g).transpose() * p);
  }

  // Parallel transport T_g -> T_h along the geodesic, in tangent coordinates (eqs. 3-4):
  //   R = B2^T R_e^h^T R_par R_e^g B2,  R_par = I - sin(m) g u^T + (cos(m) - 1) u u^T,
  // with m = |Log_g(h)| and u the unit direction of Log_g(h) in ambient coordinates.
  static Matrix transport(const Point& g, const Point& h) {
    const Rotation rg = rotation_from_origin(g);
    const Rotation rh = rotation_from_origin(h);
    check_point(g, "S2 transport: point g");
    check_point(h, "S2 transport: point h");
    const Tangent v = log_e(rg.transpose() * h);
    const double m = v.norm();
    Eigen::Matrix<double, 3, 2> moved = rg.leftCols<2>();  // R_par R_e^g B2, column by column
    if (m > 0.0) {
      const Point u = rg.leftCols<2>() * (v / m);
      const Eigen::RowVector2d ub = u.transpose() * rg.leftCols<2>();  // u^T R_e^g B2
      const trig::SinCos sc = trig::sin_cos(m);
      moved += (-sc.sin * g + (sc.cos - 1.0) * u) * ub;
    }
    return rh.leftCols<2>().transpose() * moved;
  }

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
    if (!(std::abs(n - 1.0) <= kPointTolerance))
      throw DomainError(std::string(context) + ": " + format(x) +
                        " is not a point of S2: its norm is " + format(n) +
                        " (must be 1 within " + format(kPointTolerance) + ")");
  }
};

using S2 = Sphere2;

}  // namespace riemlab
