// S^2 as a factor of a run-time manifold: the kernels of sphere2.hpp (Table I, second column) on
// plain arrays, and the vectorised batch kernels of simd_sphere2.hpp for contiguous points.
#include <algorithm>
#include <cstring>
#include <string>

#include "engine/manifold/factor.hpp"
#include "engine/manifold/maps_at.hpp"
#include "engine/manifold/simd_sphere2.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab {
namespace {

using Point = Sphere2::Point;
using Tangent = Sphere2::Tangent;
using CPoint = Eigen::Map<const Point>;
using CTangent = Eigen::Map<const Tangent>;

// The S^2 kernels read and write the doubles of Eigen's fixed-size vectors in place.
static_assert(sizeof(Point) == 3 * sizeof(double) && sizeof(Tangent) == 2 * sizeof(double));

// The prepared state at g: g (3 numbers), then R_e^g column-major (9), as MapsAt<Sphere2> keeps.
struct State {
  const double* data;
  CPoint g() const { return CPoint(data); }
  Eigen::Map<const Sphere2::Rotation> rotation() const {
    return Eigen::Map<const Sphere2::Rotation>(data + 3);
  }
};

class Sphere2Factor final : public Factor {
 public:
  const std::string& name() const override { return name_; }
  int dim() const override { return 2; }
  int ambient_dim() const override { return 3; }

  void origin(double* e) const override { Eigen::Map<Point>{e} = Sphere2::origin(); }
  void exp(const double* g, const double* v, double* x) const override {
    Eigen::Map<Point>{x} = Sphere2::exp(CPoint(g), CTangent(v));
  }
  void log(const double* g, const double* x, double* v) const override {
    Eigen::Map<Tangent>{v} = Sphere2::log(CPoint(g), CPoint(x));
  }
  void action(const double* g, const double* h, const double* p, double* out) const override {
    Eigen::Map<Point>{out} = Sphere2::action(CPoint(g), CPoint(h), CPoint(p));
  }
  void transport(const double* g, const double* h, double* r, Eigen::Index ld) const override {
    Eigen::Map<Eigen::Matrix2d, 0, Eigen::OuterStride<>>(r, 2, 2, Eigen::OuterStride<>(ld)) =
        Sphere2::transport(CPoint(g), CPoint(h));
  }
  double distance(const double* g, const double* h) const override {
    return Sphere2::distance(CPoint(g), CPoint(h));
  }
  void project(const double* x, double* out) const override {
    Eigen::Map<Point>{out} = Sphere2::project(CPoint(x));
  }
  void check_point(const double* x, std::string_view context) const override {
    Sphere2::check_point(CPoint(x), context);
  }

  int prepared_size() const override { return 12; }
  void prepare(const double* g, double* state, std::string_view context) const override {
    const MapsAt<Sphere2> at(CPoint(g), context.empty() ? "S2 Log_g: base point g" : context);
    Eigen::Map<Point>{state} = at.base();
    Eigen::Map<Sphere2::Rotation>{state + 3} = at.rotation();
  }
  void log_at(const double* state, const double* x, double* v, bool check) const override {
    const State s{state};
    const CPoint p(x);
    if (check) {  // MapsAt<Sphere2>::log
      Sphere2::check_point(p, "S2 Log_g: argument x");
      const Point y = s.rotation().transpose() * p;
      if (y.z() < 0.0 && Sphere2::planar_norm(y.x(), y.y()) <= kCutLocusTolerance) {
        Eigen::Map<Tangent>{v} = Sphere2::log(s.g(), p);  // throws its cut-locus DomainError
        return;
      }
      Eigen::Map<Tangent>{v} = Sphere2::log_e(y);
      return;
    }
    Eigen::Map<Tangent>{v} = Sphere2::log_e(s.rotation().transpose() * p);
  }
  void exp_at(const double* state, const double* v, double* x) const override {
    const State s{state};
    const CTangent t(v);
    if (!t.allFinite()) {
      Eigen::Map<Point>{x} = Sphere2::exp(s.g(), t);  // raises its DomainError for v
      return;
    }
    Eigen::Map<Point>{x} = s.rotation() * Sphere2::exp_e(t);
  }

  // The kernel on blocks of kBlock points, then the per-point map (with its checks and errors)
  // for the lanes it flagged.
  void log_at_many(const double* state, const double* x, double* v, Eigen::Index n, bool check,
                   std::string_view operation, Eigen::Index first) const override {
    const double* rotation = state + 3;
    double flags[simd::kBlock];
    for (Eigen::Index b = 0; b < n; b += simd::kBlock) {
      const std::size_t m = std::min<std::size_t>(simd::kBlock, n - b);
      if (!simd::s2_log_block(rotation, x + 3 * b, v + 2 * b, m, check, flags)) continue;
      for (std::size_t j = 0; j < m; ++j)
        if (flags[j] != 0.0)
          detail::at_index(operation, first + b + j,
                   [&] { log_at(state, x + 3 * (b + j), v + 2 * (b + j), check); });
    }
  }
  void exp_at_many(const double* state, const double* v, double* x, Eigen::Index n,
                   std::string_view operation, Eigen::Index first) const override {
    const double* rotation = state + 3;
    double flags[simd::kBlock];
    for (Eigen::Index b = 0; b < n; b += simd::kBlock) {
      const std::size_t m = std::min<std::size_t>(simd::kBlock, n - b);
      if (!simd::s2_exp_block(rotation, v + 2 * b, x + 3 * b, m, flags)) continue;
      for (std::size_t j = 0; j < m; ++j)
        if (flags[j] != 0.0)
          detail::at_index(operation, first + b + j,
                   [&] { exp_at(state, v + 2 * (b + j), x + 3 * (b + j)); });
    }
  }

 private:
  std::string name_ = "S2";
};

}  // namespace

FactorPtr sphere2_factor() {
  static const FactorPtr factor = std::make_shared<const Sphere2Factor>();
  return factor;
}

}  // namespace riemlab
