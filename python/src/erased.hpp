// The engine behind one run-time interface, for the Python module.
//
// The engine is templates over manifold types (engine/manifold/manifold.hpp); Python picks a
// manifold at run time. ManifoldApi and the object interfaces below (GaussianBase, GmmBase,
// GmrBase, TaskParametersBase) are small virtual interfaces over plain arrays of doubles; one
// template, ManifoldImpl<M> (erased_impl.hpp), implements them for a manifold M by calling the
// engine's own functions on M's fixed-size types, so every number is the engine's, bit for bit.
// Each supported manifold is instantiated once, in the translation unit of its group (generated
// by python/CMakeLists.txt), and listed in one table (all_manifolds()).
//
// Arrays: a batch is `rows` consecutive rows of doubles (numpy's C order, (N, width)), aligned to
// 16 bytes (python/src/arrays.hpp guarantees it), whose width the context fixes: a manifold's
// ambient dimension for points, its dimension for tangent vectors. Matrices are d x d, row-major.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/typed/condition.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/typed/mle.hpp"
#include "engine/typed/em.hpp"
#include "engine/typed/gmr.hpp"
#include "engine/typed/kmeans.hpp"
#include "engine/typed/time_based_init.hpp"

namespace riemlab::python {

// Every pointer handed to the engine is aligned to this many bytes (enough for Eigen's
// fixed-size vectorisable types, which are read in place).
inline constexpr std::size_t kRowAlignment = 16;

struct Rows {
  const double* data = nullptr;
  std::size_t rows = 0;
};

class ManifoldApi;
class GaussianBase;
class GmmBase;
class GmrBase;
class TaskParametersBase;
using GaussianPtr = std::shared_ptr<const GaussianBase>;
using GmmPtr = std::shared_ptr<const GmmBase>;
using GmrPtr = std::shared_ptr<const GmrBase>;
using TaskParametersPtr = std::shared_ptr<const TaskParametersBase>;

// A Gaussian with the report of the Gauss-Newton loop that produced it (riemlab::Estimate).
struct Estimated {
  GaussianPtr gaussian;
  ConvergenceReport report;
};

// One GMR answer (riemlab::GmrResult): N(mu_O, Sigma_O), the responsibilities h_i (eq. 21) and
// the report of the iterated mean (22-23).
struct GmrAnswer {
  GaussianPtr gaussian;
  std::vector<double> responsibilities;
  ConvergenceReport report;
};

struct FittedGmm {
  GmmPtr gmm;
  EmReport report;
};

// How an estimate starts and regularises (the non-template parts of MleOptions<M>,
// ProductOptions<M>, TimeBasedOptions<M>; `initial` is a point or null).
struct MleSettings {
  GaussNewtonOptions gauss_newton;
  Regularization regularization;
  const double* initial = nullptr;
};
struct ProductSettings {
  GaussNewtonOptions gauss_newton;
  bool parallel_transport = true;
  const double* initial = nullptr;
};
struct TimeBasedSettings {
  Regularization regularization = Regularization::shrinkage(1e-3);
  TimeBins bins = TimeBins::Closed;
  GaussNewtonOptions mean;
  const double* initial_mean = nullptr;
};

// A manifold of the engine (a Euclidean space, a sphere, or a product of them).
class ManifoldApi {
 public:
  virtual ~ManifoldApi() = default;

  // "R1 x S2", the engine's M::name(); key(): "R1xS2", the name Python looks it up by.
  virtual const std::string& name() const = 0;
  virtual const std::string& key() const = 0;
  virtual int dim() const = 0;
  virtual int ambient_dim() const = 0;
  // The factors of a product, in order; a manifold that is not a product is its own one factor.
  virtual std::vector<const ManifoldApi*> factors() const = 0;

  // Table I, over batches; g and h are single points. threads as BatchOptions::threads.
  virtual void origin(double* out) const = 0;
  virtual void exp(const double* g, Rows v, double* out, int threads) const = 0;
  virtual void log(const double* g, Rows x, double* out, int threads) const = 0;
  virtual void exp_pairs(Rows g, Rows v, double* out) const = 0;  // row i at base row i
  virtual void log_pairs(Rows g, Rows x, double* out) const = 0;
  virtual void action(const double* g, const double* h, Rows p, double* out) const = 0;
  virtual void transport(const double* g, const double* h, double* out) const = 0;
  virtual void transport_pairs(Rows g, Rows h, double* out) const = 0;  // N matrices
  virtual void transport_vectors(const double* g, const double* h, Rows v, double* out) const = 0;
  virtual void distance(const double* g, Rows x, double* out) const = 0;
  virtual void distance_pairs(Rows g, Rows x, double* out) const = 0;
  virtual void project(Rows x, double* out) const = 0;
  virtual void check_points(Rows x, std::string_view context) const = 0;

  // eq. (6): validates mean and covariance as Gaussian<M> does.
  virtual GaussianPtr gaussian(const double* mean, const double* covariance) const = 0;
  // Wraps an engine Gaussian<M>, given as `const Gaussian<M>*` (erased_impl.hpp: adopt<M>).
  virtual GaussianPtr adopt(const void* gaussian) const = 0;
  // eq. (7); weights null for uniform.
  virtual Estimated mle(Rows x, const double* weights, const MleSettings& settings) const = 0;
  // eqs. (12)-(15); every factor must be a Gaussian on this manifold.
  virtual Estimated product(std::span<const GaussianBase* const> factors,
                            const ProductSettings& settings) const = 0;
  // The true log-likelihood of the product (eq. 12), at every point.
  virtual void product_log_likelihood(std::span<const GaussianBase* const> factors, Rows x,
                                      double* out) const = 0;

  virtual GmmPtr gmm(std::vector<double> priors,
                     std::span<const GaussianBase* const> components) const = 0;
  virtual GmmPtr adopt_gmm(const void* gmm) const = 0;  // a `const Gmm<M>*`
  virtual GmmPtr init_time_based(Rows x, const double* times, int k,
                                 const TimeBasedSettings& settings) const = 0;
  virtual GmmPtr init_kmeans(Rows x, int k, std::uint64_t seed, const Regularization& regularization,
                             const KMeansOptions& options) const = 0;
  virtual FittedGmm fit_em(Rows x, const GmmBase& initial, const EmOptions& options) const = 0;

  // eqs. (26)-(27).
  virtual TaskParametersPtr task_parameters(const double* a, const double* b) const = 0;
  virtual TaskParametersPtr adopt_task_parameters(const void* t) const = 0;  // a TaskParameters<M>*
};

class GaussianBase {
 public:
  virtual ~GaussianBase() = default;
  virtual const ManifoldApi& manifold() const = 0;
  virtual void mean(double* out) const = 0;                // ambient
  virtual void covariance(double* out) const = 0;          // d x d
  virtual void precision(double* out) const = 0;           // Sigma^-1
  virtual double log_normalizer() const = 0;
  virtual void log_density(Rows x, double* out, int threads) const = 0;
  virtual void density(Rows x, double* out, int threads) const = 0;
  virtual void mahalanobis_squared(Rows x, double* out, int threads) const = 0;
  // n samples Exp_mu(L z) drawn in order from one std::mt19937_64(seed).
  virtual void sample(std::size_t n, std::uint64_t seed, double* out) const = 0;
  virtual GaussianPtr transported_to(const double* new_mean) const = 0;
  // The factors whose bits are set in `mask` (products only; all of them: a copy).
  virtual GaussianPtr marginal(unsigned mask) const = 0;
  // N(x_O | x_I) (eqs. 16-18) with x_I the factors of `input_mask`, one per row of `inputs`.
  virtual std::vector<Estimated> condition(unsigned input_mask, Rows inputs,
                                           const ConditionOptions& options) const = 0;
};

class GmmBase {
 public:
  virtual ~GmmBase() = default;
  virtual const ManifoldApi& manifold() const = 0;
  virtual std::size_t size() const = 0;
  virtual std::vector<double> priors() const = 0;
  virtual GaussianPtr component(std::size_t k) const = 0;
  virtual void log_density(Rows x, double* out) const = 0;
  virtual void responsibilities(Rows x, double* out) const = 0;  // N x K
  virtual double average_log_likelihood(Rows x) const = 0;
  // GMR (eqs. 19-25) with the factors of `input_mask` as input.
  virtual GmrPtr gmr(unsigned input_mask, const GmrOptions& options) const = 0;
};

class GmrBase {
 public:
  virtual ~GmrBase() = default;
  virtual const ManifoldApi& input() const = 0;
  virtual const ManifoldApi& output() const = 0;
  virtual std::vector<GmrAnswer> predict(Rows inputs) const = 0;
};

class TaskParametersBase {
 public:
  virtual ~TaskParametersBase() = default;
  virtual const ManifoldApi& manifold() const = 0;
  virtual void a(double* out) const = 0;  // d x d
  virtual void b(double* out) const = 0;  // a point
  virtual void to_global(Rows points, double* out) const = 0;  // eq. (26)
  virtual void to_local(Rows points, double* out) const = 0;
  virtual GaussianPtr to_global(const GaussianBase& local) const = 0;  // eqs. (26)-(27)
  virtual GmmPtr to_global(const GmmBase& local) const = 0;
};

// Every manifold of the module, in the order of python/CMakeLists.txt (manifold_table.cpp).
std::span<const ManifoldApi* const> all_manifolds();

// The manifold of that key ("R1xS2"), or nullptr.
const ManifoldApi* find_manifold(std::string_view key);

}  // namespace riemlab::python
