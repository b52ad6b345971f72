// The implementations behind erased.hpp, for one manifold type M: ManifoldImpl<M>, GaussianImpl<M>,
// GmmImpl<M>, TaskParametersImpl<M>. Each virtual function calls the engine's own function for M
// on M's fixed-size Eigen types, so results are the engine's bit for bit.
//
// This header declares the classes; their members are defined in four parts, each its own
// header, so that one manifold's instantiation can be spread over several translation units
// (the generated python/generated/units/*.cpp, one or more parts each; python/CMakeLists.txt):
//   erased_core.hpp         Table I maps, the Gaussian (6) and its MLE (7) and product (12-15),
//                           GMM densities, task parameters (26-27); defines manifold_api<M>()
//   erased_mixtures.hpp     EM, k-means and the time-based initialisation (Sec. III-C)
//   erased_splits.hpp       marginals, and the choice of the code for every split of a product
//                           into input and output factors that the module supports
//   erased_conditionals.hpp conditioning (16-18) and GMR (19-25) on those splits, in one or more
//                           parts
// An explicit instantiation of a class in a unit instantiates the members defined there only.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/errors.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/typed/gmm.hpp"
#include "engine/typed/task_parameters.hpp"
#include "python/src/erased.hpp"
#include "python/src/manifold_api.hpp"
#include "python/src/manifold_types.hpp"

namespace riemlab::python::erased {

// ---- Rows of doubles as the engine's fixed-size vectors, read and written in place ----------

template <class V>
std::span<const V> rows_as(Rows x) {
  static_assert(sizeof(V) == V::SizeAtCompileTime * sizeof(double) && alignof(V) <= kRowAlignment);
  return {reinterpret_cast<const V*>(x.data), x.rows};
}
template <class V>
std::span<V> out_as(double* out, std::size_t n) {
  static_assert(sizeof(V) == V::SizeAtCompileTime * sizeof(double) && alignof(V) <= kRowAlignment);
  return {reinterpret_cast<V*>(out), n};
}
template <class V>
V vector_at(const double* p) {
  V v;
  for (int i = 0; i < V::SizeAtCompileTime; ++i) v[i] = p[i];
  return v;
}
template <class V>
void put_vector(const V& v, double* out) {
  for (int i = 0; i < V::SizeAtCompileTime; ++i) out[i] = v[i];
}
template <class Mat>
Mat matrix_at(const double* p) {  // row-major
  Mat m;
  for (int i = 0; i < Mat::RowsAtCompileTime; ++i)
    for (int j = 0; j < Mat::ColsAtCompileTime; ++j) m(i, j) = p[i * Mat::ColsAtCompileTime + j];
  return m;
}
template <class Mat>
void put_matrix(const Mat& m, double* out) {
  for (int i = 0; i < Mat::RowsAtCompileTime; ++i)
    for (int j = 0; j < Mat::ColsAtCompileTime; ++j) out[i * Mat::ColsAtCompileTime + j] = m(i, j);
}

// f() for row i of a batch; an engine error is rethrown as the same type, its message prefixed
// with the operation and the row ("condition: input 3: ..."), as the engine's batch functions do.
template <class F>
auto indexed(std::string_view operation, std::string_view noun, std::size_t i, F&& f)
    -> decltype(f()) {
  const auto prefix = [&] {
    return std::string(operation) + ": " + std::string(noun) + " " + std::to_string(i) + ": ";
  };
  try {
    return f();
  } catch (const DomainError& e) {
    throw DomainError(prefix() + e.what());
  } catch (const CovarianceError& e) {
    throw CovarianceError(prefix() + e.what());
  } catch (const DimensionError& e) {
    throw DimensionError(prefix() + e.what());
  } catch (const DataError& e) {
    throw DataError(prefix() + e.what());
  } catch (const ConvergenceError& e) {
    throw ConvergenceError(prefix() + e.what());
  }
}

template <class M>
constexpr std::size_t factor_count() {
  if constexpr (requires { M::kFactors; }) return M::kFactors;
  return 1;
}

// "R1 x S2" -> "R1xS2".
inline std::string key_of(const std::string& name) {
  std::string key;
  for (char c : name)
    if (c != ' ') key += c;
  return key;
}

// ---- The classes --------------------------------------------------------------------------------

template <StaticManifold M>
class GaussianImpl final : public GaussianBase {
 public:
  explicit GaussianImpl(Gaussian<M> g) : g_(std::move(g)) {}
  const Gaussian<M>& engine() const { return g_; }
  const ManifoldApi& manifold() const override { return manifold_api<M>(); }

  void mean(double* out) const override;
  void covariance(double* out) const override;
  void precision(double* out) const override;
  double log_normalizer() const override;
  void log_density(Rows x, double* out, int threads) const override;
  void density(Rows x, double* out, int threads) const override;
  void mahalanobis_squared(Rows x, double* out, int threads) const override;
  void sample(std::size_t n, std::uint64_t seed, double* out) const override;
  GaussianPtr transported_to(const double* new_mean) const override;
  GaussianPtr marginal(unsigned mask) const override;  // erased_splits.hpp
  std::vector<Estimated> condition(unsigned mask, Rows inputs,
                                   const ConditionOptions& options) const override;  // splits

 private:
  Gaussian<M> g_;
};

template <StaticManifold M>
class GmmImpl final : public GmmBase {
 public:
  explicit GmmImpl(Gmm<M> g) : g_(std::move(g)) {}
  const Gmm<M>& engine() const { return g_; }
  const ManifoldApi& manifold() const override { return manifold_api<M>(); }

  std::size_t size() const override;
  std::vector<double> priors() const override;
  GaussianPtr component(std::size_t k) const override;
  void log_density(Rows x, double* out) const override;
  void responsibilities(Rows x, double* out) const override;
  double average_log_likelihood(Rows x) const override;
  GmrPtr gmr(unsigned mask, const GmrOptions& options) const override;  // erased_splits.hpp

 private:
  Gmm<M> g_;
};

template <StaticManifold M>
class TaskParametersImpl final : public TaskParametersBase {
 public:
  explicit TaskParametersImpl(TaskParameters<M> t) : t_(std::move(t)) {}
  const ManifoldApi& manifold() const override { return manifold_api<M>(); }

  void a(double* out) const override;
  void b(double* out) const override;
  void to_global(Rows points, double* out) const override;
  void to_local(Rows points, double* out) const override;
  GaussianPtr to_global(const GaussianBase& local) const override;
  GmmPtr to_global(const GmmBase& local) const override;

 private:
  TaskParameters<M> t_;
};

template <StaticManifold M>
class ManifoldImpl final : public ManifoldApi {
 public:
  ManifoldImpl() : name_(M::name()), key_(key_of(name_)) {}
  const std::string& name() const override { return name_; }
  const std::string& key() const override { return key_; }
  int dim() const override { return M::kDim; }
  int ambient_dim() const override { return M::kAmbientDim; }

  // erased_core.hpp
  std::vector<const ManifoldApi*> factors() const override;
  void origin(double* out) const override;
  void exp(const double* g, Rows v, double* out, int threads) const override;
  void log(const double* g, Rows x, double* out, int threads) const override;
  void exp_pairs(Rows g, Rows v, double* out) const override;
  void log_pairs(Rows g, Rows x, double* out) const override;
  void action(const double* g, const double* h, Rows p, double* out) const override;
  void transport(const double* g, const double* h, double* out) const override;
  void transport_pairs(Rows g, Rows h, double* out) const override;
  void transport_vectors(const double* g, const double* h, Rows v, double* out) const override;
  void distance(const double* g, Rows x, double* out) const override;
  void distance_pairs(Rows g, Rows x, double* out) const override;
  void project(Rows x, double* out) const override;
  void check_points(Rows x, std::string_view context) const override;
  GaussianPtr gaussian(const double* mean, const double* covariance) const override;
  GaussianPtr adopt(const void* gaussian) const override;
  Estimated mle(Rows x, const double* weights, const MleSettings& settings) const override;
  Estimated product(std::span<const GaussianBase* const> factors,
                    const ProductSettings& settings) const override;
  void product_log_likelihood(std::span<const GaussianBase* const> factors, Rows x,
                              double* out) const override;
  GmmPtr gmm(std::vector<double> priors,
             std::span<const GaussianBase* const> components) const override;
  GmmPtr adopt_gmm(const void* gmm) const override;
  TaskParametersPtr task_parameters(const double* a, const double* b) const override;
  TaskParametersPtr adopt_task_parameters(const void* t) const override;

  // erased_mixtures.hpp
  GmmPtr init_time_based(Rows x, const double* times, int k,
                         const TimeBasedSettings& settings) const override;
  GmmPtr init_kmeans(Rows x, int k, std::uint64_t seed, const Regularization& regularization,
                     const KMeansOptions& options) const override;
  FittedGmm fit_em(Rows x, const GmmBase& initial, const EmOptions& options) const override;

 private:
  std::string name_;
  std::string key_;
};

// ---- Between erased and engine objects ------------------------------------------------------------

template <StaticManifold M>
GaussianPtr adopt(Gaussian<M> g) {
  return std::make_shared<const GaussianImpl<M>>(std::move(g));
}
template <StaticManifold M>
GmmPtr adopt(Gmm<M> g) {
  return std::make_shared<const GmmImpl<M>>(std::move(g));
}

// The engine object behind an erased one on M; one on another manifold is a DimensionError
// naming both.
template <StaticManifold M>
const Gaussian<M>& unwrap(const GaussianBase& g, std::string_view context) {
  const ManifoldApi& m = manifold_api<M>();
  if (&g.manifold() != &m)
    throw DimensionError(std::string(context) + ": a Gaussian on " + g.manifold().name() +
                         " where one on " + m.name() + " is expected");
  return static_cast<const GaussianImpl<M>&>(g).engine();
}
template <StaticManifold M>
const Gmm<M>& unwrap(const GmmBase& g, std::string_view context) {
  const ManifoldApi& m = manifold_api<M>();
  if (&g.manifold() != &m)
    throw DimensionError(std::string(context) + ": a GMM on " + g.manifold().name() +
                         " where one on " + m.name() + " is expected");
  return static_cast<const GmmImpl<M>&>(g).engine();
}

template <StaticManifold M>
std::vector<Gaussian<M>> unwrap_all(std::span<const GaussianBase* const> list,
                                    std::string_view context) {
  std::vector<Gaussian<M>> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(unwrap<M>(*list[i], std::string(context) + " " + std::to_string(i)));
  return out;
}

}  // namespace riemlab::python::erased
