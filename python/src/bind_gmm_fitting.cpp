// Fitting a riemlab.GMM on any manifold (Sec. III-C): EM (engine/mixture/em.hpp) from the
// k-means++ initialisation (kmeans.hpp) or the time-based one of the toy example (Sec. IV,
// time_based_init.hpp): GMM.fit, GMM.kmeans, GMM.time_based and gmm.em.
#include <pybind11/stl.h>

#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/mixture/kmeans.hpp"
#include "engine/mixture/time_based_init.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

int read_k(py::handle k) {
  return static_cast<int>(
      read_integer(k, "k", std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

TimeBins read_bins(const std::string& bins) {
  if (bins == "closed") return TimeBins::Closed;
  if (bins == "reference") return TimeBins::ReferenceHalfOpen;
  throw py::value_error("bins: expected 'closed' or 'reference', got '" + bins + "'");
}

// The R1 factor holding the time: `time_factor`, or by default the first R1 factor of a product.
int time_factor_of(const Manifold& m, py::handle time_factor) {
  if (!time_factor.is_none()) {
    const auto f =
        static_cast<int>(read_integer(time_factor, "time_factor", 0, m.factor_count() - 1));
    if (m.factor(f).name() != "R1")
      throw DimensionError("time_factor: factor " + std::to_string(f) + " of " + m.key() + " is " +
                           m.factor(f).name() + ", not R1 (the time)");
    return f;
  }
  for (int i = 0; i < m.factor_count() && m.factor_count() > 1; ++i)
    if (m.factor(i).name() == "R1") return i;
  throw DimensionError("the time-based initialisation needs times=(N,) or a product with an R1 "
                       "factor (the time); " + m.key() + " has none");
}

// The times of a time-based initialisation: `times` (N,), or the column of the time factor.
std::vector<double> times_of(const Manifold& m, const RowsArg& x, py::handle times,
                             py::handle time_factor) {
  if (!times.is_none()) {
    const std::span<const double> t =
        read_vector(times, "times", static_cast<std::ptrdiff_t>(x.n), "one time per point")
            .numbers();
    return {t.begin(), t.end()};
  }
  const Eigen::VectorXd t =
      x.columns().row(m.point_offset(time_factor_of(m, time_factor))).transpose();
  return {t.data(), t.data() + t.size()};
}

Gmm<Manifold> time_based(const Manifold& m, const RowsArg& x, int k, py::handle times,
                         py::handle time_factor, const TimeBasedOptions<Manifold>& options) {
  const std::vector<double> t = times_of(m, x, times, time_factor);
  py::gil_scoped_release release;
  return init_time_based(m, x.columns(), t, k, options);
}

PyGmm gmm_time_based(const PyManifold& manifold, py::handle x, py::handle k, py::handle times,
                     py::handle time_factor, py::handle regularization, const std::string& bins,
                     py::handle start, double tolerance, int max_iterations) {
  const Manifold& m = manifold.manifold;
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  TimeBasedOptions<Manifold> options{read_regularization(regularization, "regularization"),
                                     read_bins(bins), gauss_newton(tolerance, max_iterations, true),
                                     std::nullopt};
  if (!start.is_none())
    options.initial_mean = read_row(start, "start", m.ambient_dim(), a_point_of(m)).vector();
  const int clusters = read_k(k);
  return {std::make_shared<const Gmm<Manifold>>(
              time_based(m, points, clusters, times, time_factor, options)),
          std::nullopt};
}

// k-means++ seeding from one std::mt19937_64(seed), as a C++ caller seeds it.
Gmm<Manifold> kmeans_gmm(const Manifold& m, const RowsArg& x, int k, std::uint64_t seed,
                         const Regularization& regularization, const KMeansOptions& options) {
  py::gil_scoped_release release;
  std::mt19937_64 rng(seed);
  return init_kmeans(m, x.columns(), k, rng, regularization, options);
}

PyGmm gmm_kmeans(const PyManifold& manifold, py::handle x, py::handle k, py::handle seed,
                 py::handle regularization, int max_iterations, double tolerance) {
  const Manifold& m = manifold.manifold;
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const int clusters = read_k(k);
  const std::uint64_t s = read_seed(seed, "seed");
  const Regularization r = read_regularization(regularization, "regularization");
  const KMeansOptions options{max_iterations, gauss_newton(tolerance, 100, true)};
  return {std::make_shared<const Gmm<Manifold>>(kmeans_gmm(m, points, clusters, s, r, options)),
          std::nullopt};
}

EmOptions em_options(double tolerance, int max_steps, int min_steps, py::handle regularization,
                     double mle_tolerance, int mle_max_iterations, double min_component_weight) {
  EmOptions o;
  o.tolerance = tolerance;
  o.max_steps = max_steps;
  o.min_steps = min_steps;
  o.regularization = read_regularization(regularization, "regularization");
  o.mle = gauss_newton(mle_tolerance, mle_max_iterations, true);
  o.min_component_weight = min_component_weight;
  return o;
}

PyGmm run_em(const RowsArg& x, const Gmm<Manifold>& initial, const EmOptions& options) {
  py::gil_scoped_release release;
  EmFit<Manifold> fit = fit_em(x.columns(), initial, options);
  return {std::make_shared<const Gmm<Manifold>>(std::move(fit.gmm)), std::move(fit.report)};
}

PyGmm gmm_em(const PyGmm& self, py::handle x, double tolerance, int max_steps, int min_steps,
             py::handle regularization, double mle_tolerance, int mle_max_iterations,
             double min_component_weight) {
  const Manifold& m = self.gmm->manifold();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  return run_em(points, *self.gmm,
                em_options(tolerance, max_steps, min_steps, regularization, mle_tolerance,
                           mle_max_iterations, min_component_weight));
}

PyGmm gmm_fit(const PyManifold& manifold, py::handle x, py::handle k, const std::string& init,
              py::handle seed, py::handle times, py::handle time_factor, const std::string& bins,
              double tolerance, int max_steps, int min_steps, py::handle regularization,
              double mle_tolerance, int mle_max_iterations, double min_component_weight,
              int kmeans_max_iterations) {
  const Manifold& m = manifold.manifold;
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const int clusters = read_k(k);
  const EmOptions options = em_options(tolerance, max_steps, min_steps, regularization,
                                       mle_tolerance, mle_max_iterations, min_component_weight);
  if (init == "time") {
    // As the toy example: the bins' MLEs with EM's regularisation and Gauss-Newton options.
    const TimeBasedOptions<Manifold> start{options.regularization, read_bins(bins), options.mle,
                                           std::nullopt};
    return run_em(points, time_based(m, points, clusters, times, time_factor, start), options);
  }
  if (init == "kmeans++") {
    const std::uint64_t s = read_seed(seed, "seed");
    const KMeansOptions start{kmeans_max_iterations, options.mle};
    return run_em(points, kmeans_gmm(m, points, clusters, s, options.regularization, start),
                  options);
  }
  throw py::value_error("init: expected 'kmeans++' or 'time', got '" + init + "'");
}

constexpr const char* kEmDoc =
    R"doc(EM from this model (Sec. III-C): E step with eq. (6), M step a weighted MLE per component (7).

Stops when |L_s - L_{s-1}| < tolerance after min_steps, at max_steps, or at a step that would lower
the average log-likelihood L (the best model is returned). Returns a new GMM with .report.
Raises DataError when a component loses its data (total responsibility < min_component_weight).)doc";

constexpr const char* kFitDoc = R"doc(A K-component GMM fitted to the rows of x by EM (Sec. III-C).

init: "kmeans++" (k-means++ seeding from std::mt19937_64(seed), Lloyd iterations with the
geodesic distance, then each cluster's MLE) or "time" (the toy example's: the time axis split into
k equal bins, each bin's MLE; times= gives the times, else the R1 factor time_factor, by default
the first R1 factor). Both initialisations use EM's regularization and mle_tolerance. Then EM as
GMM.em. The result has .report (EmReport: the average log-likelihood trace, steps, stop).)doc";

constexpr const char* kTimeBasedDoc =
    R"doc(The time-based initialisation (Sec. IV): the time range split into k equal bins, component k the regularised MLE (7) of bin k's points, priors 1/k.

bins: "closed" (the last bin holds t_max) or "reference" (every bin half-open, the reference
library's rule). start: where each bin's MLE starts (default the bin's first point).)doc";

}  // namespace

void add_fitting(py::class_<PyGmm>& cls) {
  const Regularization shrinkage = Regularization::shrinkage(1e-3);
  cls.def("em", &gmm_em, "x"_a, py::kw_only(), "tolerance"_a = 1e-5, "max_steps"_a = 100,
          "min_steps"_a = 5, "regularization"_a = shrinkage, "mle_tolerance"_a = 1e-10,
          "mle_max_iterations"_a = 100, "min_component_weight"_a = 1e-6, kEmDoc)
      .def_static("fit", &gmm_fit, "manifold"_a, "x"_a, "k"_a, py::kw_only(), "init"_a = "kmeans++",
                  "seed"_a = 0, "times"_a = py::none(), "time_factor"_a = py::none(),
                  "bins"_a = "closed", "tolerance"_a = 1e-5, "max_steps"_a = 100, "min_steps"_a = 5,
                  "regularization"_a = shrinkage, "mle_tolerance"_a = 1e-10,
                  "mle_max_iterations"_a = 100, "min_component_weight"_a = 1e-6,
                  "kmeans_max_iterations"_a = 100, kFitDoc)
      .def_static("time_based", &gmm_time_based, "manifold"_a, "x"_a, "k"_a, py::kw_only(),
                  "times"_a = py::none(), "time_factor"_a = py::none(),
                  "regularization"_a = shrinkage, "bins"_a = "closed", "start"_a = py::none(),
                  "tolerance"_a = 1e-10, "max_iterations"_a = 100, kTimeBasedDoc)
      .def_static(
          "kmeans", &gmm_kmeans, "manifold"_a, "x"_a, "k"_a, py::kw_only(), "seed"_a = 0,
          "regularization"_a = shrinkage, "max_iterations"_a = 100, "tolerance"_a = 1e-10,
          "The k-means++ initialisation: seeding from std::mt19937_64(seed), Lloyd "
          "iterations with the geodesic distance and Karcher means, then each cluster's MLE.");
}

}  // namespace riemlab::python
