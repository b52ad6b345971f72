// S^3, the unit quaternions (w first), as a factor of a run-time manifold: the kernels of
// sphere3.hpp (Table I, third column) on plain arrays.
#include <string>

#include "engine/manifold/factor.hpp"
#include "engine/manifold/maps_at.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab {
namespace {

using S3 = UnitQuaternion;
using CQuaternion = Eigen::Map<const S3::Point>;
using CTangent3 = Eigen::Map<const S3::Tangent>;

class Sphere3Factor final : public Factor {
 public:
  const std::string& name() const override { return name_; }
  int dim() const override { return 3; }
  int ambient_dim() const override { return 4; }

  void origin(double* e) const override { Eigen::Map<S3::Point>{e} = S3::origin(); }
  void exp(const double* g, const double* v, double* x) const override {
    Eigen::Map<S3::Point>{x} = S3::exp(CQuaternion(g), CTangent3(v));
  }
  void log(const double* g, const double* x, double* v) const override {
    Eigen::Map<S3::Tangent>{v} = S3::log(CQuaternion(g), CQuaternion(x));
  }
  void action(const double* g, const double* h, const double* p, double* out) const override {
    Eigen::Map<S3::Point>{out} = S3::action(CQuaternion(g), CQuaternion(h), CQuaternion(p));
  }
  void transport(const double* g, const double* h, double* r, Eigen::Index ld) const override {
    Eigen::Map<Eigen::Matrix3d, 0, Eigen::OuterStride<>>(r, 3, 3, Eigen::OuterStride<>(ld)) =
        S3::transport(CQuaternion(g), CQuaternion(h));
  }
  double distance(const double* g, const double* h) const override {
    return S3::distance(CQuaternion(g), CQuaternion(h));
  }
  void project(const double* x, double* out) const override {
    Eigen::Map<S3::Point>{out} = S3::project(CQuaternion(x));
  }
  void check_point(const double* x, std::string_view context) const override {
    S3::check_point(CQuaternion(x), context);
  }

  // The state: g, then g^-1 (MapsAt<UnitQuaternion>).
  int prepared_size() const override { return 8; }
  void prepare(const double* g, double* state, std::string_view context) const override {
    S3::check_point(CQuaternion(g), context.empty() ? "S3 Log_g: base point g" : context);
    Eigen::Map<S3::Point>{state} = CQuaternion(g);
    Eigen::Map<S3::Point>{state + 4} = S3::inverse(CQuaternion(g));
  }
  void log_at(const double* state, const double* x, double* v, bool check) const override {
    if (check) S3::check_point(CQuaternion(x), "S3 Log_g: argument q");
    Eigen::Map<S3::Tangent>{v} = S3::log_e(S3::multiply(CQuaternion(state + 4), CQuaternion(x)));
  }
  void exp_at(const double* state, const double* v, double* x) const override {
    const CTangent3 t(v);
    if (!t.allFinite()) {
      Eigen::Map<S3::Point>{x} = S3::exp(CQuaternion(state), t);  // raises its DomainError for v
      return;
    }
    Eigen::Map<S3::Point>{x} = S3::multiply(CQuaternion(state), S3::exp_e(t));
  }

 private:
  std::string name_ = "S3";
};

}  // namespace

FactorPtr sphere3_factor() {
  static const FactorPtr factor = std::make_shared<const Sphere3Factor>();
  return factor;
}

}  // namespace riemlab
