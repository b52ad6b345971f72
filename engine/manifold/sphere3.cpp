#include "engine/manifold/sphere3.hpp"

#include "engine/manifold/maps_at.hpp"

namespace riemlab {

Eigen::Matrix4d UnitQuaternion::left_matrix(const Point& g) {
  Eigen::Matrix4d m;
  m << g[0], -g[1], -g[2], -g[3],  //
      g[1], g[0], -g[3], g[2],     //
      g[2], g[3], g[0], -g[1],     //
      g[3], -g[2], g[1], g[0];
  return m;
}

UnitQuaternion::Basis UnitQuaternion::tangent_basis(const Point& g) {
  return left_matrix(g).rightCols<3>();
}

UnitQuaternion::Matrix UnitQuaternion::transport(const Point& g, const Point& h) {
  check_point(g, "S3 transport: point g");
  check_point(h, "S3 transport: point h");
  const Basis bg = tangent_basis(g);
  const Point target = g.dot(h) < 0.0 ? Point(-h) : h;
  const Tangent v = log_e(multiply(inverse(g), target));
  const double m = v.norm();
  Basis moved = bg;  // R_par Q_g B3
  if (m > 0.0) {
    const Point u = bg * (v / m);
    const Eigen::RowVector3d ub = u.transpose() * bg;
    moved += (-std::sin(m) * g + (std::cos(m) - 1.0) * u) * ub;
  }
  return tangent_basis(target).transpose() * moved;
}

void UnitQuaternion::throw_not_a_point(const Point& x, double norm, std::string_view context) {
  throw DomainError(std::string(context) + ": " + format(x) + " is not a unit quaternion: its norm is " +
                    format(norm) + " (must be 1 within " + format(kPointTolerance) + ")");
}

// MapsAt<UnitQuaternion> (maps_at.hpp): g^-1 once, then Log_g(q) = Log_e(g^-1 * q), Exp_g(v) = g * Exp_e(v).
MapsAt<UnitQuaternion>::MapsAt(const Point& g, std::string_view context)
    : g_(g), inverse_(UnitQuaternion::inverse(g)) {
  UnitQuaternion::check_point(g, context);
}

MapsAt<UnitQuaternion>::Tangent MapsAt<UnitQuaternion>::log(const Point& q) const {
  UnitQuaternion::check_point(q, "S3 Log_g: argument q");
  return log_unchecked(q);
}

MapsAt<UnitQuaternion>::Tangent MapsAt<UnitQuaternion>::log_unchecked(const Point& q) const {
  return UnitQuaternion::log_e(UnitQuaternion::multiply(inverse_, q));
}

MapsAt<UnitQuaternion>::Point MapsAt<UnitQuaternion>::exp(const Tangent& v) const {
  if (!v.allFinite()) return UnitQuaternion::exp(g_, v);  // raises its DomainError for v
  return UnitQuaternion::multiply(g_, UnitQuaternion::exp_e(v));
}

}  // namespace riemlab
