// The core part of ManifoldImpl<M> (erased_impl.hpp): Table I over batches (the batch kernels of
// engine/manifold/batch.hpp), the Gaussian (6) with the batch densities of
// engine/gaussian/batch.hpp, MLE (7), product (12-15), GMM densities and task parameters
// (26-27). RIEMLAB_PYTHON_CORE(M) instantiates it and defines manifold_api<M>().
#pragma once

#include <cmath>
#include <optional>
#include <random>

#include "engine/typed/batch.hpp"
#include "engine/typed/mle.hpp"
#include "engine/typed/product.hpp"
#include "engine/typed/batch.hpp"
#include "python/src/erased_impl.hpp"

namespace riemlab::python::erased {

// ---- GaussianImpl -----------------------------------------------------------------------------

template <StaticManifold M>
void GaussianImpl<M>::mean(double* out) const {
  put_vector(g_.mean(), out);
}
template <StaticManifold M>
void GaussianImpl<M>::covariance(double* out) const {
  put_matrix(g_.covariance(), out);
}
template <StaticManifold M>
void GaussianImpl<M>::precision(double* out) const {
  put_matrix(g_.precision(), out);
}
template <StaticManifold M>
double GaussianImpl<M>::log_normalizer() const {
  return g_.log_normalizer();
}
template <StaticManifold M>
void GaussianImpl<M>::log_density(Rows x, double* out, int threads) const {
  log_density_many<M>(g_, rows_as<typename M::Point>(x), std::span<double>(out, x.rows),
                      BatchOptions{threads});
}
// Gaussian::density is std::exp(log_density(x)).
template <StaticManifold M>
void GaussianImpl<M>::density(Rows x, double* out, int threads) const {
  log_density(x, out, threads);
  for (std::size_t i = 0; i < x.rows; ++i) out[i] = std::exp(out[i]);
}
template <StaticManifold M>
void GaussianImpl<M>::mahalanobis_squared(Rows x, double* out, int threads) const {
  mahalanobis_squared_many<M>(g_, rows_as<typename M::Point>(x), std::span<double>(out, x.rows),
                              BatchOptions{threads});
}
// As n calls of Gaussian::sample(rng) on one std::mt19937_64(seed).
template <StaticManifold M>
void GaussianImpl<M>::sample(std::size_t n, std::uint64_t seed, double* out) const {
  std::mt19937_64 rng(seed);
  for (typename M::Point& p : out_as<typename M::Point>(out, n)) p = g_.sample(rng);
}
template <StaticManifold M>
GaussianPtr GaussianImpl<M>::transported_to(const double* new_mean) const {
  return adopt(g_.transported_to(vector_at<typename M::Point>(new_mean)));
}

// ---- GmmImpl ----------------------------------------------------------------------------------

template <StaticManifold M>
std::size_t GmmImpl<M>::size() const {
  return g_.size();
}
template <StaticManifold M>
std::vector<double> GmmImpl<M>::priors() const {
  return g_.priors();
}
template <StaticManifold M>
GaussianPtr GmmImpl<M>::component(std::size_t k) const {
  return adopt(g_.component(k));
}
template <StaticManifold M>
void GmmImpl<M>::log_density(Rows x, double* out) const {
  const auto points = rows_as<typename M::Point>(x);
  for (std::size_t i = 0; i < points.size(); ++i)
    out[i] = indexed("GMM logpdf", "point", i, [&] { return g_.log_density(points[i]); });
}
// Gmm::responsibilities(x), written into row i of out.
template <StaticManifold M>
void GmmImpl<M>::responsibilities(Rows x, double* out) const {
  const auto points = rows_as<typename M::Point>(x);
  const std::size_t k = g_.size();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::span<double> h(out + i * k, k);
    const double total =
        indexed("GMM predict_proba", "point", i, [&] { return g_.log_joint(points[i], h); });
    for (double& v : h) v = std::exp(v - total);
  }
}
template <StaticManifold M>
double GmmImpl<M>::average_log_likelihood(Rows x) const {
  return g_.average_log_likelihood(rows_as<typename M::Point>(x));
}

// ---- TaskParametersImpl -----------------------------------------------------------------------

template <StaticManifold M>
void TaskParametersImpl<M>::a(double* out) const {
  put_matrix(t_.a(), out);
}
template <StaticManifold M>
void TaskParametersImpl<M>::b(double* out) const {
  put_vector(t_.b(), out);
}
template <StaticManifold M>
void TaskParametersImpl<M>::to_global(Rows points, double* out) const {
  const auto x = rows_as<typename M::Point>(points);
  const auto y = out_as<typename M::Point>(out, x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    y[i] = indexed("to_global", "point", i, [&] { return t_.to_global(x[i]); });
}
template <StaticManifold M>
void TaskParametersImpl<M>::to_local(Rows points, double* out) const {
  const auto x = rows_as<typename M::Point>(points);
  const auto y = out_as<typename M::Point>(out, x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    y[i] = indexed("to_local", "point", i, [&] { return t_.to_local(x[i]); });
}
template <StaticManifold M>
GaussianPtr TaskParametersImpl<M>::to_global(const GaussianBase& local) const {
  return adopt(t_.to_global(unwrap<M>(local, "to_global")));
}
template <StaticManifold M>
GmmPtr TaskParametersImpl<M>::to_global(const GmmBase& local) const {
  return adopt(t_.to_global(unwrap<M>(local, "to_global")));
}

// ---- ManifoldImpl: Table I --------------------------------------------------------------------

template <StaticManifold M>
std::vector<const ManifoldApi*> ManifoldImpl<M>::factors() const {
  if constexpr (factor_count<M>() > 1) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return std::vector<const ManifoldApi*>{&manifold_api<typename M::template Factor<I>>()...};
    }(std::make_index_sequence<M::kFactors>{});
  } else {
    return {this};
  }
}
template <StaticManifold M>
void ManifoldImpl<M>::origin(double* out) const {
  put_vector(M::origin(), out);
}
template <StaticManifold M>
void ManifoldImpl<M>::exp(const double* g, Rows v, double* out, int threads) const {
  exp_many<M>(vector_at<typename M::Point>(g), rows_as<typename M::Tangent>(v),
              out_as<typename M::Point>(out, v.rows), BatchOptions{threads});
}
template <StaticManifold M>
void ManifoldImpl<M>::log(const double* g, Rows x, double* out, int threads) const {
  log_many<M>(vector_at<typename M::Point>(g), rows_as<typename M::Point>(x),
              out_as<typename M::Tangent>(out, x.rows), BatchOptions{threads});
}
template <StaticManifold M>
void ManifoldImpl<M>::exp_pairs(Rows g, Rows v, double* out) const {
  const auto base = rows_as<typename M::Point>(g);
  const auto t = rows_as<typename M::Tangent>(v);
  const auto y = out_as<typename M::Point>(out, t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = indexed("exp", "row", i, [&] { return M::exp(base[i], t[i]); });
}
template <StaticManifold M>
void ManifoldImpl<M>::log_pairs(Rows g, Rows x, double* out) const {
  const auto base = rows_as<typename M::Point>(g);
  const auto p = rows_as<typename M::Point>(x);
  const auto y = out_as<typename M::Tangent>(out, p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    y[i] = indexed("log", "row", i, [&] { return M::log(base[i], p[i]); });
}
// M::action checks p only on spheres; here g, h and every p are checked on every manifold.
template <StaticManifold M>
void ManifoldImpl<M>::action(const double* g, const double* h, Rows p, double* out) const {
  using Point = typename M::Point;
  const Point from = vector_at<Point>(g), to = vector_at<Point>(h);
  M::check_point(from, "action: g");
  M::check_point(to, "action: h");
  const auto x = rows_as<Point>(p);
  const auto y = out_as<Point>(out, x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    y[i] = indexed("action", "point", i, [&] {
      M::check_point(x[i], "action: point p");
      return M::action(from, to, x[i]);
    });
}
template <StaticManifold M>
void ManifoldImpl<M>::transport(const double* g, const double* h, double* out) const {
  put_matrix(M::transport(vector_at<typename M::Point>(g), vector_at<typename M::Point>(h)), out);
}
template <StaticManifold M>
void ManifoldImpl<M>::transport_pairs(Rows g, Rows h, double* out) const {
  const auto from = rows_as<typename M::Point>(g), to = rows_as<typename M::Point>(h);
  for (std::size_t i = 0; i < from.size(); ++i)
    put_matrix(indexed("transport", "row", i, [&] { return M::transport(from[i], to[i]); }),
               out + i * M::kDim * M::kDim);
}
// R v for every row v, R = M::transport(g, h) (eqs. 3-4), as a C++ caller computes it.
template <StaticManifold M>
void ManifoldImpl<M>::transport_vectors(const double* g, const double* h, Rows v, double* out) const {
  const typename M::Matrix r =
      M::transport(vector_at<typename M::Point>(g), vector_at<typename M::Point>(h));
  const auto t = rows_as<typename M::Tangent>(v);
  const auto y = out_as<typename M::Tangent>(out, t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = r * t[i];
}
// M::distance does not check its arguments; here they are.
template <StaticManifold M>
void ManifoldImpl<M>::distance(const double* g, Rows x, double* out) const {
  const typename M::Point from = vector_at<typename M::Point>(g);
  M::check_point(from, "distance: g");
  const auto p = rows_as<typename M::Point>(x);
  for (std::size_t i = 0; i < p.size(); ++i)
    out[i] = indexed("distance", "point", i, [&] {
      M::check_point(p[i], "distance: point x");
      return M::distance(from, p[i]);
    });
}
template <StaticManifold M>
void ManifoldImpl<M>::distance_pairs(Rows g, Rows x, double* out) const {
  const auto from = rows_as<typename M::Point>(g), p = rows_as<typename M::Point>(x);
  for (std::size_t i = 0; i < p.size(); ++i)
    out[i] = indexed("distance", "row", i, [&] {
      M::check_point(from[i], "distance: point g");
      M::check_point(p[i], "distance: point x");
      return M::distance(from[i], p[i]);
    });
}
template <StaticManifold M>
void ManifoldImpl<M>::project(Rows x, double* out) const {
  const auto p = rows_as<typename M::Point>(x);
  const auto y = out_as<typename M::Point>(out, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    y[i] = M::project(p[i]);
    try {
      M::check_point(y[i], "project");
    } catch (const DomainError&) {
      throw DomainError("project: point " + std::to_string(i) + ": " + format(p[i]) +
                        " has no nearest point on " + M::name());
    }
  }
}
template <StaticManifold M>
void ManifoldImpl<M>::check_points(Rows x, std::string_view context) const {
  const auto p = rows_as<typename M::Point>(x);
  for (std::size_t i = 0; i < p.size(); ++i)
    M::check_point(p[i], std::string(context) + " " + std::to_string(i));
}

// ---- ManifoldImpl: Gaussians, GMMs, task parameters ------------------------------------------

template <StaticManifold M>
GaussianPtr ManifoldImpl<M>::gaussian(const double* mean, const double* covariance) const {
  return erased::adopt(Gaussian<M>(vector_at<typename M::Point>(mean),
                                   matrix_at<typename M::Matrix>(covariance)));
}
template <StaticManifold M>
GaussianPtr ManifoldImpl<M>::adopt(const void* gaussian) const {
  return erased::adopt(*static_cast<const Gaussian<M>*>(gaussian));
}
template <StaticManifold M>
Estimated ManifoldImpl<M>::mle(Rows x, const double* weights, const MleSettings& s) const {
  MleOptions<M> options{s.gauss_newton, s.regularization, std::nullopt};
  if (s.initial) options.initial = vector_at<typename M::Point>(s.initial);
  Estimate<M> e = riemlab::mle<M>(rows_as<typename M::Point>(x),
                                  weights ? std::span<const double>(weights, x.rows)
                                          : std::span<const double>(),
                                  options);
  return {erased::adopt(std::move(e.gaussian)), std::move(e.report)};
}
template <StaticManifold M>
Estimated ManifoldImpl<M>::product(std::span<const GaussianBase* const> factors,
                                   const ProductSettings& s) const {
  const std::vector<Gaussian<M>> g = unwrap_all<M>(factors, "product: Gaussian");
  ProductOptions<M> options{s.gauss_newton, s.parallel_transport, std::nullopt};
  if (s.initial) options.initial = vector_at<typename M::Point>(s.initial);
  Estimate<M> e = riemlab::product<M>(std::span<const Gaussian<M>>(g), options);
  return {erased::adopt(std::move(e.gaussian)), std::move(e.report)};
}
template <StaticManifold M>
void ManifoldImpl<M>::product_log_likelihood(std::span<const GaussianBase* const> factors, Rows x,
                                             double* out) const {
  const std::vector<Gaussian<M>> g = unwrap_all<M>(factors, "product_log_likelihood: Gaussian");
  const auto p = rows_as<typename M::Point>(x);
  for (std::size_t i = 0; i < p.size(); ++i)
    out[i] = indexed("product_log_likelihood", "point", i, [&] {
      return riemlab::product_log_likelihood<M>(std::span<const Gaussian<M>>(g), p[i]);
    });
}
template <StaticManifold M>
GmmPtr ManifoldImpl<M>::gmm(std::vector<double> priors,
                            std::span<const GaussianBase* const> components) const {
  return erased::adopt(Gmm<M>(std::move(priors), unwrap_all<M>(components, "GMM: component")));
}
template <StaticManifold M>
GmmPtr ManifoldImpl<M>::adopt_gmm(const void* gmm) const {
  return erased::adopt(*static_cast<const Gmm<M>*>(gmm));
}
template <StaticManifold M>
TaskParametersPtr ManifoldImpl<M>::task_parameters(const double* a, const double* b) const {
  return std::make_shared<const TaskParametersImpl<M>>(TaskParameters<M>(
      matrix_at<typename M::Matrix>(a), vector_at<typename M::Point>(b)));
}
template <StaticManifold M>
TaskParametersPtr ManifoldImpl<M>::adopt_task_parameters(const void* t) const {
  return std::make_shared<const TaskParametersImpl<M>>(*static_cast<const TaskParameters<M>*>(t));
}

}  // namespace riemlab::python::erased

// Instantiates the core part for one manifold and defines its manifold_api<M>().
#define RIEMLAB_PYTHON_CORE(...)                                                        \
  template class riemlab::python::erased::ManifoldImpl<__VA_ARGS__>;                    \
  template class riemlab::python::erased::GaussianImpl<__VA_ARGS__>;                    \
  template class riemlab::python::erased::GmmImpl<__VA_ARGS__>;                         \
  template class riemlab::python::erased::TaskParametersImpl<__VA_ARGS__>;              \
  template <>                                                                           \
  const ::riemlab::python::ManifoldApi& riemlab::python::manifold_api<__VA_ARGS__>() {  \
    static const ::riemlab::python::erased::ManifoldImpl<__VA_ARGS__> instance;         \
    return instance;                                                                    \
  }
