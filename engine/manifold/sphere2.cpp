#include "engine/manifold/sphere2.hpp"

#include "engine/manifold/maps_at.hpp"

namespace riemlab {

Sphere2::Rotation Sphere2::rotation_from_origin(const Point& g) {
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

Sphere2::Basis Sphere2::tangent_basis(const Point& g) { return rotation_from_origin(g).leftCols<2>(); }

Sphere2::Point Sphere2::exp(const Point& g, const Tangent& v) {
  check_point(g, "S2 Exp_g: base point g");
  check_tangent(v, "S2 Exp_g");
  return rotation_from_origin(g) * exp_e(v);
}

Sphere2::Tangent Sphere2::log(const Point& g, const Point& x) {
  check_point(g, "S2 Log_g: base point g");
  check_point(x, "S2 Log_g: argument x");
  const Point y = rotation_from_origin(g).transpose() * x;
  if (y.z() < 0.0 && planar_norm(y.x(), y.y()) <= kCutLocusTolerance)
    throw DomainError("S2 Log_g: x = " + format(x) +
                      " is the antipode of the base point (the cut locus) g = " + format(g) +
                      ", where no unique logarithm exists");
  return log_e(y);
}

Sphere2::Point Sphere2::action(const Point& g, const Point& h, const Point& p) {
  check_point(p, "S2 action: point p");
  return rotation_from_origin(h) * (rotation_from_origin(g).transpose() * p);
}

Sphere2::Matrix Sphere2::transport(const Point& g, const Point& h) {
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

void Sphere2::throw_at_cut_locus(const Point& x) {
  throw DomainError("S2 Log: the point " + format(x) +
                    " is the antipode of the base point (the cut locus), where no unique "
                    "logarithm exists");
}

void Sphere2::throw_not_a_point(const Point& x, double norm, std::string_view context) {
  throw DomainError(std::string(context) + ": " + format(x) + " is not a point of S2: its norm is " +
                    format(norm) + " (must be 1 within " + format(kPointTolerance) + ")");
}

// MapsAt<Sphere2> (maps_at.hpp): R_e^g once, then Log_g(x) = Log_e(R_e^g^T x), Exp_g(v) = R_e^g Exp_e(v).
MapsAt<Sphere2>::MapsAt(const Point& g, std::string_view context) : g_(g) {
  Sphere2::check_point(g, context);
  rotation_ = Sphere2::rotation_from_origin(g);
}

MapsAt<Sphere2>::Tangent MapsAt<Sphere2>::log(const Point& x) const {
  Sphere2::check_point(x, "S2 Log_g: argument x");
  const Point y = rotation_.transpose() * x;
  if (y.z() < 0.0 && Sphere2::planar_norm(y.x(), y.y()) <= kCutLocusTolerance)
    return Sphere2::log(g_, x);  // throws its cut-locus DomainError
  return Sphere2::log_e(y);
}

MapsAt<Sphere2>::Tangent MapsAt<Sphere2>::log_unchecked(const Point& x) const {
  return Sphere2::log_e(rotation_.transpose() * x);
}

MapsAt<Sphere2>::Point MapsAt<Sphere2>::exp(const Tangent& v) const {
  if (!v.allFinite()) return Sphere2::exp(g_, v);  // raises its DomainError for v
  return rotation_ * Sphere2::exp_e(v);
}

}  // namespace riemlab
