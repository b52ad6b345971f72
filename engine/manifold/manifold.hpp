// A manifold chosen at run time: a Cartesian product of factors R^n, S^2, S^3, SPD(n) (paper
// Sec. II-A; SPD(n) beyond the paper, docs/conventions.md),
// built from the paper's notation ("R1xR3xS3") or by composition (R(1) * R(3) * S3).
//
// A point is the concatenation of the factors' points, a tangent vector the concatenation of
// their tangent vectors in the bases of eq. (5) (R1 x S2: point (t, x, y, z), tangent
// (dt, v1, v2)); every map of Table I works factor by factor with the factor's own fixed-size
// kernel (factor.hpp), and transport is block diagonal. Covariances are dim() x dim() matrices in
// the tangent space at their mean. A Manifold is a small immutable value: copies share it.
//
// Every algorithm of the engine (engine/gaussian/, engine/mixture/) works on this type; the
// compile-time types S2, S3, Euclidean<D>, Product<...> are typed views of it (engine/typed/).
//
// Limits, checked before any work (docs/conventions.md): a factor R^n has n <= kMaxFactorDim,
// SPD(n) n <= kMaxSpdSize; a manifold has at most kMaxFactors factors and dimension at most kMaxDim; a name is at most
// kMaxNameLength characters.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/linalg/small_buffer.hpp"
#include "engine/manifold/factor.hpp"
#include "engine/manifold/maps_at.hpp"

namespace riemlab {

inline constexpr int kMaxFactorDim = 1024;
inline constexpr int kMaxSpdSize = 16;  // n of a factor SPD(n): dimension n(n+1)/2 <= 136
inline constexpr int kMaxFactors = 64;
inline constexpr int kMaxDim = 1024;
inline constexpr std::size_t kMaxNameLength = 4096;

using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;
using ConstMatrixRef = Eigen::Ref<const Eigen::MatrixXd>;
using MatrixRef = Eigen::Ref<Eigen::MatrixXd>;

class Manifold {
 public:
  using Point = Eigen::VectorXd;
  using Tangent = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;

  // "R1xR3xS3", also "R1 x S2", "r1*s2", "R^1 × S^2": factors R<n>, S2, S3, SPD<n> joined by x, *
  // or ×.
  // Throws DimensionError naming the text and what is wrong in it.
  static Manifold parse(std::string_view text);
  static Manifold euclidean(int n);  // R^n
  static const Manifold& sphere2();
  static const Manifold& sphere3();

  // The product of the given factors, in order (at least one).
  explicit Manifold(std::vector<FactorPtr> factors);

  // The product of two manifolds: a's factors, then b's.
  friend Manifold operator*(const Manifold& a, const Manifold& b);

  int dim() const { return layout_->tangent_offset.back(); }
  int ambient_dim() const { return layout_->point_offset.back(); }
  int factor_count() const { return static_cast<int>(layout_->factors.size()); }
  const Factor& factor(int i) const { return *layout_->factors[i]; }
  const FactorPtr& factor_ptr(int i) const { return layout_->factors[i]; }
  // Where factor i starts in a point and in a tangent vector; i = factor_count() gives the sizes.
  int point_offset(int i) const { return layout_->point_offset[i]; }
  int tangent_offset(int i) const { return layout_->tangent_offset[i]; }

  const std::string& name() const { return layout_->name; }  // "R1 x S2"
  const std::string& key() const { return layout_->key; }    // "R1xS2"
  bool operator==(const Manifold& other) const { return key() == other.key(); }

  // The product of the factors listed (distinct, each in [0, factor_count())), in that order: a
  // single factor stands for itself. Throws DimensionError naming a bad or repeated index.
  Manifold sub(std::span<const int> factors) const;

  // Table I. Sizes are checked (DimensionError), then each factor's map checks its arguments
  // (DomainError). Outputs must have the right size already.
  Eigen::VectorXd origin() const;
  void exp(ConstVectorRef g, ConstVectorRef v, VectorRef x) const;                  // eq. (1)
  void log(ConstVectorRef g, ConstVectorRef x, VectorRef v) const;                  // eq. (2)
  void action(ConstVectorRef g, ConstVectorRef h, ConstVectorRef p, VectorRef out) const;
  void transport(ConstVectorRef g, ConstVectorRef h, MatrixRef r) const;            // eqs. (3)-(4)
  double distance(ConstVectorRef g, ConstVectorRef h) const;  // sqrt of the sum of squares
  void project(ConstVectorRef x, VectorRef out) const;        // the nearest point (normalises)
  void check_point(ConstVectorRef x, std::string_view context) const;

  Eigen::VectorXd exp(ConstVectorRef g, ConstVectorRef v) const;
  Eigen::VectorXd log(ConstVectorRef g, ConstVectorRef x) const;
  Eigen::VectorXd action(ConstVectorRef g, ConstVectorRef h, ConstVectorRef p) const;
  Eigen::MatrixXd transport(ConstVectorRef g, ConstVectorRef h) const;
  Eigen::VectorXd project(ConstVectorRef x) const;

  // DimensionError unless x has ambient_dim() (a point) or dim() (a tangent) numbers; `what`
  // names the argument ("Gaussian on R1 x S2: mean").
  void check_point_size(Eigen::Index size, std::string_view what) const;
  void check_tangent_size(Eigen::Index size, std::string_view what) const;
  void check_matrix_size(Eigen::Index rows, Eigen::Index cols, std::string_view what) const;

 private:
  struct Layout {
    std::vector<FactorPtr> factors;
    std::vector<int> point_offset;    // factor_count() + 1 entries
    std::vector<int> tangent_offset;
    std::string name, key;
  };
  std::shared_ptr<const Layout> layout_;
};

// The run-time maps at one base point (maps_at.hpp): each factor prepared once (S^2's R_e^g,
// S^3's g^-1), the results bit for bit those of Manifold::log / exp.
template <>
class MapsAt<Manifold> {
 public:
  // Checks g (context names it in the DomainError).
  MapsAt(const Manifold& manifold, ConstVectorRef g, std::string_view context = {});

  const Manifold& manifold() const { return manifold_; }
  const Eigen::VectorXd& base() const { return g_; }

  void log(ConstVectorRef x, VectorRef v) const;  // checks x
  void exp(ConstVectorRef v, VectorRef x) const;  // checks v
  Eigen::VectorXd log(ConstVectorRef x) const;
  Eigen::VectorXd exp(ConstVectorRef v) const;
  // For an x already validated (and projected) by the caller: no checks.
  void log_unchecked(const double* x, double* v) const;

  // Columns of x (points) to columns of v (tangents), and back: on a single S^2 factor with
  // contiguous columns, through the vectorised kernels. A bad point throws the DomainError of the
  // first, prefixed with `operation` and its index (plus `first`).
  void log_columns(ConstMatrixRef x, MatrixRef v, bool check, std::string_view operation,
                   Eigen::Index first = 0) const;
  void exp_columns(ConstMatrixRef v, MatrixRef x, std::string_view operation,
                   Eigen::Index first = 0) const;

 private:
  Manifold manifold_;
  Eigen::VectorXd g_;
  SmallBuffer<double, 48> state_;     // each factor's prepared state, one after the other
  SmallBuffer<int, 9> state_offset_;  // factor_count() + 1 entries
};

}  // namespace riemlab
