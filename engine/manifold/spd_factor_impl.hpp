// The SPD(n) factor itself (spd_factor.cpp says what it computes), a template over N = 2, 3
// (fixed-size kernels) and Eigen::Dynamic, each instantiated in a file of its own
// (spd_factor_2.cpp, spd_factor_3.cpp, spd_factor_n.cpp): the three in one file took the
// compiler 24 s and 978 MB. Only those files and the factory include this header.
#pragma once

#include <array>
#include <memory>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/linalg/cholesky.hpp"
#include "engine/linalg/symmetric_eigen.hpp"
#include "engine/linalg/symmetric_function.hpp"
#include "engine/manifold/factor.hpp"
#include "engine/manifold/manifold.hpp"
#include "engine/manifold/point_checks.hpp"

namespace riemlab::spd_detail {


constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kSqrtHalf = 0.70710678118654752440;

// The state of the largest factor, SPD(kMaxSpdSize): g^1/2 and g^-1/2.
using StateBuffer = std::array<double, 2 * kMaxSpdSize * kMaxSpdSize>;

// N = 2 or 3 (fixed-size kernels, no allocation), Eigen::Dynamic for the other n.
template <int N>
class SpdFactor final : public Factor {
 public:
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  using RowMajor = Eigen::Matrix<double, N, N, Eigen::RowMajor>;

  explicit SpdFactor(int n) : n_(n), d_(n * (n + 1) / 2), name_("SPD") {
    name_ += std::to_string(n);
    for (int i = 0; i < n; ++i) pairs_.push_back({i, i});
    for (int k = 1; k < n; ++k)
      for (int i = 0; i + k < n; ++i) pairs_.push_back({i, i + k});
  }

  const std::string& name() const override { return name_; }
  int dim() const override { return d_; }
  int ambient_dim() const override { return n_ * n_; }

  void origin(double* e) const override { write(Mat::Identity(n_, n_), e); }
  void exp(const double* g, const double* v, double* x) const override {
    StateBuffer state;
    prepare(g, state.data(), name_ + " Exp_g: base point g");
    exp_at(state.data(), v, x);
  }
  void log(const double* g, const double* x, double* v) const override {
    StateBuffer state;
    prepare(g, state.data(), {});
    log_at(state.data(), x, v, true);
  }
  void action(const double* g, const double* h, const double* p, double* out) const override;
  void transport(const double* g, const double* h, double* r, Eigen::Index ld) const override;
  double distance(const double* g, const double* h) const override;
  void project(const double* x, double* out) const override {
    Mat s = read(x);
    symmetrize(s);
    write(s, out);
  }
  void check_point(const double* x, std::string_view context) const override {
    (void)checked(x, context);
  }

  int prepared_size() const override { return 2 * n_ * n_; }
  void prepare(const double* g, double* state, std::string_view context) const override;
  void log_at(const double* state, const double* x, double* v, bool check) const override;
  void exp_at(const double* state, const double* v, double* x) const override;

 private:
  Mat read(const double* x) const { return Eigen::Map<const RowMajor>(x, n_, n_); }
  void write(const Mat& m, double* x) const { Eigen::Map<RowMajor>(x, n_, n_) = m; }
  Eigen::Map<const Mat> half(const double* state) const { return {state, n_, n_}; }
  Eigen::Map<const Mat> inverse_half(const double* state) const {
    return {state + n_ * n_, n_, n_};
  }

  // The Mandel coordinates of a symmetric W, and back (the order of the header).
  void mandel(const Mat& w, double* v) const {
    for (int k = 0; k < d_; ++k) {
      const auto [i, j] = pairs_[k];
      v[k] = i == j ? w(i, i) : kSqrt2 * w(i, j);
    }
  }
  Mat unmandel(const double* v) const {
    Mat w(n_, n_);
    for (int k = 0; k < d_; ++k) {
      const auto [i, j] = pairs_[k];
      w(i, j) = w(j, i) = i == j ? v[k] : kSqrtHalf * v[k];
    }
    return w;
  }

  [[noreturn]] void fail(const double* x, std::string_view context, const std::string& why) const {
    throw DomainError(std::string(context) + ": " + format(read(x)) + " is not a point of " +
                      name_ + ": " + why);
  }
  Mat checked(const double* x, std::string_view context) const;
  std::string entry(int i, int j) const;
  std::string asymmetry(const Mat& a, int i, int j) const;
  SymmetricEigen<N> positive_eigen(const Mat& s, const double* x,
                                   std::string_view context) const;
  SymmetricEigen<N> whitened_eigen(const double* state, const Mat& s,
                                   std::string_view operation) const;

  int n_, d_;
  std::string name_;
  std::vector<std::array<int, 2>> pairs_;  // (i, j), i <= j, of each tangent coordinate
};

// "x_ij" (n <= 10) or "x_i,j"; appends and snprintf, no literal + temporary string (GCC 12's
// false -Wstringop-overflow in PCH translation units).
template <int N>
std::string SpdFactor<N>::entry(int i, int j) const {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, n_ <= 10 ? "x_%d%d" : "x_%d,%d", i, j);
  return buffer;
}

// Why a is not symmetric at (i, j), i > j: the two entries, their difference and the bound.
template <int N>
std::string SpdFactor<N>::asymmetry(const Mat& a, int i, int j) const {
  const double bound = kSpdSymmetryTolerance * std::sqrt(a(i, i) * a(j, j));
  std::string out = "it is not symmetric: ";
  out += entry(j, i);
  out += " = ";
  out += format(a(j, i));
  out += " and ";
  out += entry(i, j);
  out += " = ";
  out += format(a(i, j));
  out += " differ by ";
  out += format(std::abs(a(i, j) - a(j, i)));
  out += ", more than ";
  out += format(kSpdSymmetryTolerance);
  out += " sqrt(";
  out += entry(j, j);
  out += ' ';
  out += entry(i, i);
  out += ") = ";
  out += format(bound);
  return out;
}

// The symmetric part of x once x is checked (docs/conventions.md): finite, symmetric within
// kSpdSymmetryTolerance of its diagonal, positive definite (a Cholesky factorisation succeeds;
// the eigenvalues are computed only for the message).
template <int N>
typename SpdFactor<N>::Mat SpdFactor<N>::checked(const double* x, std::string_view context) const {
  const Mat a = read(x);
  if (!a.allFinite()) fail(x, context, "it is not finite");
  for (int j = 0; j < n_; ++j)
    for (int i = j + 1; i < n_; ++i) {
      const double scale = std::sqrt(a(i, i) * a(j, j));
      const double gap = std::abs(a(i, j) - a(j, i));
      if (scale > 0.0 && gap > kSpdSymmetryTolerance * scale)
        fail(x, context, asymmetry(a, i, j));
    }
  Mat s = a;
  symmetrize(s);
  if (!Cholesky<N>(s).positive_definite()) {
    const SymmetricEigen<N> e = symmetric_eigen<N>(s);
    fail(x, context,
         "it is not positive definite: its smallest eigenvalue is " + format(e.values[0]) +
             " (largest " + format(e.values[n_ - 1]) + ")");
  }
  return s;
}

// The eigendecomposition of the checked s, whose eigenvalues must all be positive: a matrix that
// passed the Cholesky test can still have a computed eigenvalue <= 0 when its condition number
// is beyond about 1e16 (singular to working precision).
template <int N>
SymmetricEigen<N> SpdFactor<N>::positive_eigen(const Mat& s, const double* x,
                                               std::string_view context) const {
  SymmetricEigen<N> e = symmetric_eigen<N>(s);
  if (!(e.values[0] > 0.0))
    fail(x, context,
         "it is singular to working precision: its smallest eigenvalue is " +
             format(e.values[0]) + " (largest " + format(e.values[n_ - 1]) + ")");
  return e;
}

// The eigendecomposition of g^-1/2 s g^-1/2 for a checked s and the state at g; its eigenvalues
// too must be positive (they are unless s or g is singular to working precision).
template <int N>
SymmetricEigen<N> SpdFactor<N>::whitened_eigen(const double* state, const Mat& s,
                                               std::string_view operation) const {
  Mat z = inverse_half(state) * s * inverse_half(state);
  symmetrize(z);
  SymmetricEigen<N> e = symmetric_eigen<N>(z);
  if (!(e.values[0] > 0.0))
    throw DomainError(name_ + " " + std::string(operation) + ": x = " + format(s) +
                      " is singular to working precision beside the base point g: the smallest "
                      "eigenvalue of g^-1/2 x g^-1/2 is " + format(e.values[0]));
  return e;
}

// The state at g: g^1/2, then g^-1/2 (column-major, both symmetric).
template <int N>
void SpdFactor<N>::prepare(const double* g, double* state, std::string_view context) const {
  const std::string own = context.empty() ? name_ + " Log_g: base point g" : std::string();
  const std::string_view what = context.empty() ? std::string_view(own) : context;
  const SymmetricEigen<N> e = positive_eigen(checked(g, what), g, what);
  Eigen::Map<Mat>(state, n_, n_) = spectral_function(e, [](double l) { return std::sqrt(l); });
  Eigen::Map<Mat>(state + n_ * n_, n_, n_) =
      spectral_function(e, [](double l) { return 1.0 / std::sqrt(l); });
}

// Log_g(x) = mandel(logm(g^-1/2 x g^-1/2)) (eq. 2).
template <int N>
void SpdFactor<N>::log_at(const double* state, const double* x, double* v, bool check) const {
  Mat s = check ? checked(x, name_ + " Log_g: argument x") : read(x);
  if (!check) symmetrize(s);
  const SymmetricEigen<N> e = whitened_eigen(state, s, "Log_g");
  mandel(spectral_function(e, [](double l) { return std::log(l); }), v);
}

// Exp_g(u) = g^1/2 expm(W) g^1/2 (eq. 1), formed as B B^T with B = g^1/2 Q diag(e^(l/2)) for
// W = Q diag(l) Q^T: symmetric and positive definite by construction.
template <int N>
void SpdFactor<N>::exp_at(const double* state, const double* v, double* x) const {
  check_tangent(Eigen::Map<const Eigen::VectorXd>(v, d_), name_ + " Exp_g");
  const SymmetricEigen<N> e = symmetric_eigen<N>(unmandel(v));
  const Vec root = (0.5 * e.values).array().exp();
  const Mat b = half(state) * e.vectors * root.asDiagonal();
  Mat out = b * b.transpose();
  symmetrize(out);
  if (!out.allFinite() || !Cholesky<N>(out).positive_definite())
    throw DomainError(name_ + " Exp_g: tangent vector " +
                      format(Eigen::Map<const Eigen::VectorXd>(v, d_)) +
                      " leaves the range of doubles: the eigenvalues of its whitened matrix W "
                      "span [" + format(e.values[0]) + ", " + format(e.values[n_ - 1]) +
                      "] and g^1/2 expm(W) g^1/2 overflows or is singular to working precision");
  write(out, x);
}

// A_g^h(p) = C p C^T with C = h^1/2 g^-1/2 (Table I's action for SPD(n)).
template <int N>
void SpdFactor<N>::action(const double* g, const double* h, const double* p, double* out) const {
  StateBuffer at_g, at_h;
  prepare(g, at_g.data(), name_ + " action: point g");
  prepare(h, at_h.data(), name_ + " action: point h");
  const Mat s = checked(p, name_ + " action: point p");
  const Mat c = half(at_h.data()) * inverse_half(at_g.data());
  Mat moved = c * s * c.transpose();
  symmetrize(moved);
  write(moved, out);
}

// The geodesic distance ||logm(g^-1/2 h g^-1/2)||_F = sqrt(sum_k log(l_k)^2).
template <int N>
double SpdFactor<N>::distance(const double* g, const double* h) const {
  StateBuffer at_g;
  prepare(g, at_g.data(), name_ + " distance: point g");
  const SymmetricEigen<N> e =
      whitened_eigen(at_g.data(), checked(h, name_ + " distance: point h"), "distance");
  return std::sqrt(e.values.array().log().square().sum());
}

// Parallel transport from T_g to T_h along the geodesic: W -> F W F^T on the whitened tangents,
// F = h^-1/2 g^1/2 (g^-1/2 h g^-1/2)^1/2 (the header), as the d x d matrix whose column q is the
// Mandel coordinates of F B_q F^T, B_q the q-th basis matrix. F is exactly orthogonal; the
// computed one is within about cond * 1e-16 of orthogonal for points of condition number cond,
// and is brought back to orthogonal to working precision by the Newton-Schulz iteration
// F <- F (3 I - F^T F) / 2 (quadratic: one or two steps), so that R is an isometry of the
// coordinates (R R^T = I) for every pair of points.
template <int N>
void SpdFactor<N>::transport(const double* g, const double* h, double* r, Eigen::Index ld) const {
  StateBuffer at_g, at_h;
  prepare(g, at_g.data(), name_ + " transport: point g");
  prepare(h, at_h.data(), name_ + " transport: point h");
  Mat sh = read(h);
  symmetrize(sh);
  const SymmetricEigen<N> e = whitened_eigen(at_g.data(), sh, "transport");
  const Mat root = spectral_function(e, [](double l) { return std::sqrt(l); });
  Mat f = inverse_half(at_h.data()) * half(at_g.data()) * root;
  const double tolerance = 4.0 * n_ * std::numeric_limits<double>::epsilon();
  for (int step = 0;; ++step) {
    const Mat defect = f.transpose() * f - Mat::Identity(n_, n_);
    const double size = defect.cwiseAbs().maxCoeff();
    if (size <= tolerance || (step == 4 && size <= 1e3 * tolerance)) break;
    // Newton-Schulz converges while F's singular values are within (0, sqrt 3); it is near 1
    // unless g^-1/2 h g^-1/2 has a condition number near 1 / epsilon.
    if (!(size < 0.5) || step == 4)
      throw DomainError(name_ + " transport: g = " + format(read(g)) + ", h = " +
                        format(read(h)) + ": the transport is not computable to working "
                        "precision (the eigenvalues of g^-1/2 h g^-1/2 span [" +
                        format(e.values[0]) + ", " + format(e.values[n_ - 1]) + "])");
    f -= 0.5 * f * defect;
  }
  for (int q = 0; q < d_; ++q) {
    const auto [i, j] = pairs_[q];
    for (int p = 0; p < d_; ++p) {
      const auto [a, b] = pairs_[p];
      // (F B_q F^T)_ab, then its Mandel weight (sqrt 2 off the diagonal).
      const double entry = i == j ? f(a, i) * f(b, i)
                                  : kSqrtHalf * (f(a, i) * f(b, j) + f(a, j) * f(b, i));
      r[p + q * ld] = a == b ? entry : kSqrt2 * entry;
    }
  }
}

}  // namespace riemlab::spd_detail
