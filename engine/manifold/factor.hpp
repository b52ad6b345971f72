// One factor of a manifold chosen at run time (paper Sec. II-A): R^n, S^2, S^3 or SPD(n).
//
// A Manifold (manifold.hpp) is a product of factors; each factor kind implements the maps of
// Table I on plain arrays of doubles with its own closed-form, fixed-size kernels
// (euclidean.hpp, sphere2.hpp, sphere3.hpp; SPD(n) in spd_factor.cpp), and the Manifold places them at their offsets.
// Points have ambient_dim() numbers, tangent vectors dim() numbers in the basis of eq. (5),
// matrices dim() x dim() column-major, written into a block of a larger matrix whose leading
// dimension (distance between columns) is `ld`.
//
// A new factor kind is one new file: a class implementing this interface and a parse function,
// listed in factor_kinds.cpp (docs/architecture.md).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>

#include "engine/errors.hpp"

namespace riemlab {

class Factor {
 public:
  virtual ~Factor() = default;

  virtual const std::string& name() const = 0;  // "R3", "S2", "S3", "SPD2"
  virtual int dim() const = 0;                  // tangent dimension
  virtual int ambient_dim() const = 0;          // numbers of a point
  // True for R^n: the factor a time-based initialisation can split (R1) and where every map is
  // affine.
  virtual bool euclidean() const { return false; }

  // Table I. Each checks its arguments and throws the kernel's DomainError.
  virtual void origin(double* e) const = 0;
  virtual void exp(const double* g, const double* v, double* x) const = 0;          // eq. (1)
  virtual void log(const double* g, const double* x, double* v) const = 0;          // eq. (2)
  virtual void action(const double* g, const double* h, const double* p, double* out) const = 0;
  virtual void transport(const double* g, const double* h, double* r, Eigen::Index ld) const = 0;
  virtual double distance(const double* g, const double* h) const = 0;
  virtual void project(const double* x, double* out) const = 0;
  virtual void check_point(const double* x, std::string_view context) const = 0;

  // The maps at one fixed base point g (MapsAt): prepare() validates g once and writes what
  // depends on g alone (S^2: R_e^g; S^3: g^-1; SPD(n): g^1/2, g^-1/2) into state[0, prepared_size()). log_at and
  // exp_at are then bit for bit log(g, x) and exp(g, v), with the same checks when `check` is
  // set; unchecked, x must be a validated point of the factor.
  virtual int prepared_size() const = 0;
  virtual void prepare(const double* g, double* state, std::string_view context) const = 0;
  virtual void log_at(const double* state, const double* x, double* v, bool check) const = 0;
  virtual void exp_at(const double* state, const double* v, double* x) const = 0;

  // n points (tangents) stored contiguously, one after the other: the batch forms of log_at and
  // exp_at. The default loops; S^2 runs its vectorised kernels (simd_sphere2.hpp). A bad point
  // throws the DomainError of the first one, as the loop would, prefixed with `operation` and its
  // index among the n (offset by `first`).
  virtual void log_at_many(const double* state, const double* x, double* v, Eigen::Index n,
                           bool check, std::string_view operation, Eigen::Index first) const;
  virtual void exp_at_many(const double* state, const double* v, double* x, Eigen::Index n,
                           std::string_view operation, Eigen::Index first) const;
};

using FactorPtr = std::shared_ptr<const Factor>;

// The factor kinds (factor_kinds.cpp): a factor from its name in the paper's notation ("R3",
// "S2", "S3", "SPD2"), or nullptr if no kind knows the name; throws DimensionError for a known
// kind with a size out of range ("R0", "R100000", "SPD17").
FactorPtr parse_factor(std::string_view name);

// Each kind's constructor (euclidean_factor.cpp, sphere2_factor.cpp, sphere3_factor.cpp,
// spd_factor.cpp).
FactorPtr euclidean_factor(int n);  // R^n, 1 <= n <= kMaxFactorDim (manifold.hpp)
FactorPtr sphere2_factor();
FactorPtr sphere3_factor();
FactorPtr spd_factor(int n);  // SPD(n), 1 <= n <= kMaxSpdSize (manifold.hpp)

// Names the kinds accept, for error messages: "R<n> (1 <= n <= 1024), S2, S3, SPD<n> (1 <= n <=
// 16)".
std::string factor_kinds_help();

namespace detail {

// f() for the point of index i of a batch; a DomainError is rethrown naming the operation and
// the index (the factors' batch forms and engine/manifold/batch.hpp's).
template <class F>
auto at_index(std::string_view operation, long long i, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const DomainError& e) {
    throw DomainError(std::string(operation) + ": point " + std::to_string(i) + ": " + e.what());
  }
}

}  // namespace detail

}  // namespace riemlab
