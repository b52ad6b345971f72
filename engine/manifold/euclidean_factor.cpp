// R^n as a factor of a run-time manifold (Table I, first column): Exp_g(v) = g + v,
// Log_g(x) = x - g, A_g^h(p) = p - g + h, parallel transport the identity.
#include <cstdio>
#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/factor.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/manifold/point_checks.hpp"

namespace riemlab {
namespace {

using Vec = Eigen::Map<Eigen::VectorXd>;
using ConstVec = Eigen::Map<const Eigen::VectorXd>;

class EuclideanFactor final : public Factor {
 public:
  explicit EuclideanFactor(int n) : n_(n) {
    char name[16];  // (not "R" + to_string: GCC 12 warns -Wstringop-overflow falsely on that)
    std::snprintf(name, sizeof name, "R%d", n);
    name_ = name;
  }

  const std::string& name() const override { return name_; }
  int dim() const override { return n_; }
  int ambient_dim() const override { return n_; }
  bool euclidean() const override { return true; }

  void origin(double* e) const override { Vec{e, n_}.setZero(); }
  void exp(const double* g, const double* v, double* x) const override {
    check_point(g, "Exp_g: base point g");
    check_tangent(ConstVec{v, n_}, "Exp_g");
    Vec{x, n_} = ConstVec{g, n_} + ConstVec{v, n_};
  }
  void log(const double* g, const double* x, double* v) const override {
    check_point(g, "Log_g: base point g");
    check_point(x, "Log_g: argument x");
    Vec{v, n_} = ConstVec{x, n_} - ConstVec{g, n_};
  }
  void action(const double* g, const double* h, const double* p, double* out) const override {
    Vec{out, n_} = ConstVec{p, n_} - ConstVec{g, n_} + ConstVec{h, n_};
  }
  void transport(const double*, const double*, double* r, Eigen::Index ld) const override {
    Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>(r, n_, n_, Eigen::OuterStride<>(ld))
        .setIdentity();
  }
  double distance(const double* g, const double* h) const override {
    return (ConstVec{h, n_} - ConstVec{g, n_}).norm();
  }
  void project(const double* x, double* out) const override { Vec{out, n_} = ConstVec{x, n_}; }
  void check_point(const double* x, std::string_view context) const override {
    if (!ConstVec{x, n_}.allFinite())
      throw DomainError(std::string(context) + ": point " + format(ConstVec{x, n_}) + " of " +
                        name_ + " is not finite");
  }

  // The state is g itself, checked once.
  int prepared_size() const override { return n_; }
  void prepare(const double* g, double* state, std::string_view context) const override {
    check_point(g, context.empty() ? "Log_g: base point g" : context);
    Vec{state, n_} = ConstVec{g, n_};
  }
  void log_at(const double* state, const double* x, double* v, bool check) const override {
    if (check) check_point(x, "Log_g: argument x");
    Vec{v, n_} = ConstVec{x, n_} - ConstVec{state, n_};
  }
  void exp_at(const double* state, const double* v, double* x) const override {
    check_tangent(ConstVec{v, n_}, "Exp_g");
    Vec{x, n_} = ConstVec{state, n_} + ConstVec{v, n_};
  }

 private:
  int n_;
  std::string name_;
};

}  // namespace

FactorPtr euclidean_factor(int n) {
  if (n < 1 || n > kMaxFactorDim)
    throw DimensionError("R^n needs 1 <= n <= " + std::to_string(kMaxFactorDim) + ", got R" +
                         std::to_string(n));
  return std::make_shared<const EuclideanFactor>(n);
}

}  // namespace riemlab
