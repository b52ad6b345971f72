// riemlab.GMM (Sec. III-C: EM with k-means++ or time-based initialisation), riemlab.Gmr
// (eqs. 19-25), riemlab.TaskParameters (26-27), riemlab.TpGmm (Sec. III-D) and riemlab.EmReport.
#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {

Regularization read_regularization(py::handle value, const char* name);  // bind_gaussians.cpp

namespace {

using namespace pybind11::literals;

constexpr int kIntMax = std::numeric_limits<int>::max();

int read_k(py::handle k) {
  return static_cast<int>(read_integer(k, "k", std::numeric_limits<int>::min(), kIntMax));
}

const ManifoldApi& manifold_of(const PyGmm& g) { return g.gmm->manifold(); }

PyGaussian component(const PyGmm& g, py::ssize_t k) {
  const auto n = static_cast<py::ssize_t>(g.gmm->size());
  if (k < 0) k += n;
  if (k < 0 || k >= n) throw py::index_error("component index out of range for " + std::to_string(n));
  return {g.gmm->component(static_cast<std::size_t>(k)), std::nullopt, std::nullopt};
}

PyGmm make_gmm(const PyManifold& manifold, py::handle priors, py::handle components) {
  const RowsArg p = read_vector(priors, "priors", -1, "one prior per component");
  std::vector<GaussianPtr> keep;
  const std::vector<const GaussianBase*> list = read_gaussians(components, "components", keep);
  return {manifold.get().gmm(std::vector<double>(p.data(), p.data() + p.rows.rows), list), std::nullopt};
}

TimeBins read_bins(const std::string& bins) {
  if (bins == "closed") return TimeBins::Closed;
  if (bins == "reference") return TimeBins::ReferenceHalfOpen;
  throw py::value_error("bins: expected 'closed' or 'reference', got '" + bins + "'");
}

// The times of a time-based initialisation: `times` (N,), or the column of the R1 factor
// `time_factor` (default: the first R1 factor of a product).
std::vector<double> times_of(const ManifoldApi& m, const RowsArg& x, py::handle times,
                             py::handle time_factor) {
  if (!times.is_none()) {
    const RowsArg t = read_vector(times, "times", static_cast<std::ptrdiff_t>(x.rows.rows),
                                  "one time per point");
    return std::vector<double>(t.data(), t.data() + t.rows.rows);
  }
  const std::vector<const ManifoldApi*> f = m.factors();
  int factor = -1;
  if (!time_factor.is_none()) {
    factor = static_cast<int>(read_integer(time_factor, "time_factor", 0, static_cast<std::int64_t>(f.size()) - 1));
    if (f[factor]->key() != "R1")
      throw DimensionError("time_factor: factor " + std::to_string(factor) + " of " + m.key() +
                           " is " + f[factor]->key() + ", not R1 (the time)");
  } else {
    for (std::size_t i = 0; i < f.size() && factor < 0; ++i)
      if (f[i]->key() == "R1" && f.size() > 1) factor = static_cast<int>(i);
    if (factor < 0)
      throw DimensionError("the time-based initialisation needs times=(N,) or a product with an "
                           "R1 factor (the time); " + m.key() + " has none");
  }
  int offset = 0;
  for (int i = 0; i < factor; ++i) offset += f[i]->ambient_dim();
  const int a = m.ambient_dim();
  std::vector<double> t(x.rows.rows);
  for (std::size_t n = 0; n < t.size(); ++n) t[n] = x.data()[n * a + offset];
  return t;
}

GmmPtr time_based(const ManifoldApi& m, const RowsArg& x, int k, py::handle times,
                  py::handle time_factor, const TimeBasedSettings& settings) {
  const std::vector<double> t = times_of(m, x, times, time_factor);
  py::gil_scoped_release release;
  return m.init_time_based(x.rows, t.data(), k, settings);
}

PyGmm gmm_time_based(const PyManifold& manifold, py::handle x, py::handle k, py::handle times,
                     py::handle time_factor, py::handle regularization, const std::string& bins,
                     py::handle start, double tolerance, int max_iterations) {
  const ManifoldApi& m = manifold.get();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  std::optional<RowsArg> initial;
  if (!start.is_none()) initial = read_row(start, "start", m.ambient_dim(), "a point of " + m.key());
  const TimeBasedSettings settings{read_regularization(regularization, "regularization"),
                                   read_bins(bins), gauss_newton(tolerance, max_iterations, true),
                                   initial ? initial->data() : nullptr};
  return {time_based(m, points, read_k(k), times, time_factor, settings), std::nullopt};
}

PyGmm gmm_kmeans(const PyManifold& manifold, py::handle x, py::handle k, py::handle seed,
                 py::handle regularization, int max_iterations, double tolerance) {
  const ManifoldApi& m = manifold.get();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const int clusters = read_k(k);
  const std::uint64_t s = read_seed(seed, "seed");
  const Regularization r = read_regularization(regularization, "regularization");
  const KMeansOptions options{max_iterations, gauss_newton(tolerance, 100, true)};
  py::gil_scoped_release release;
  return {m.init_kmeans(points.rows, clusters, s, r, options), std::nullopt};
}

EmOptions em_options(double tolerance, int max_steps, int min_steps, const Regularization& r,
                     double mle_tolerance, int mle_max_iterations, double min_component_weight) {
  EmOptions o;
  o.tolerance = tolerance;
  o.max_steps = max_steps;
  o.min_steps = min_steps;
  o.regularization = r;
  o.mle = gauss_newton(mle_tolerance, mle_max_iterations, true);
  o.min_component_weight = min_component_weight;
  return o;
}

PyGmm run_em(const ManifoldApi& m, const RowsArg& x, const GmmBase& initial, const EmOptions& o) {
  FittedGmm fit;
  {
    py::gil_scoped_release release;
    fit = m.fit_em(x.rows, initial, o);
  }
  return {std::move(fit.gmm), std::move(fit.report)};
}

PyGmm gmm_em(const PyGmm& self, py::handle x, double tolerance, int max_steps, int min_steps,
             py::handle regularization, double mle_tolerance, int mle_max_iterations,
             double min_component_weight) {
  const ManifoldApi& m = manifold_of(self);
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  return run_em(m, points, *self.gmm,
                em_options(tolerance, max_steps, min_steps,
                           read_regularization(regularization, "regularization"), mle_tolerance,
                           mle_max_iterations, min_component_weight));
}

PyGmm gmm_fit(const PyManifold& manifold, py::handle x, py::handle k, const std::string& init,
              py::handle seed, py::handle times, py::handle time_factor, const std::string& bins,
              double tolerance, int max_steps, int min_steps, py::handle regularization,
              double mle_tolerance, int mle_max_iterations, double min_component_weight,
              int kmeans_max_iterations) {
  const ManifoldApi& m = manifold.get();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const int clusters = read_k(k);
  const EmOptions options =
      em_options(tolerance, max_steps, min_steps, read_regularization(regularization, "regularization"),
                 mle_tolerance, mle_max_iterations, min_component_weight);
  GmmPtr initial;
  if (init == "time") {
    // As the toy example: the bins' MLEs with EM's regularisation and Gauss-Newton options.
    const TimeBasedSettings settings{options.regularization, read_bins(bins), options.mle, nullptr};
    initial = time_based(m, points, clusters, times, time_factor, settings);
  } else if (init == "kmeans++") {
    const std::uint64_t s = read_seed(seed, "seed");
    const KMeansOptions kmeans{kmeans_max_iterations, options.mle};
    py::gil_scoped_release release;
    initial = m.init_kmeans(points.rows, clusters, s, options.regularization, kmeans);
  } else {
    throw py::value_error("init: expected 'kmeans++' or 'time', got '" + init + "'");
  }
  return run_em(m, points, *initial, options);
}

// f(points, out) over the rows of x into (N, width) or, for one row, (width,) / a float.
template <class F>
py::object per_point(const ManifoldApi& m, py::handle x, int width, bool scalar, F&& f) {
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  py::array_t<double> out = scalar ? new_vector(points.rows.rows)
                                   : new_rows(points.rows.rows, width, points.single, "the result");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    f(points.rows, o);
  }
  if (scalar && points.single) return py::float_(o[0]);
  return out;
}

const char* stop_name(EmStop s) {
  switch (s) {
    case EmStop::Converged: return "converged";
    case EmStop::StepCap: return "step_cap";
    case EmStop::LikelihoodDecreased: return "likelihood_decreased";
  }
  return "";
}

GmrOptions gmr_options(double marginal_below, bool parallel_transport, double tolerance,
                       int max_iterations, bool raise) {
  const GaussNewtonOptions gn = gauss_newton(tolerance, max_iterations, raise);
  return GmrOptions{ConditionOptions{gn, parallel_transport}, gn, marginal_below};
}

PyGmr make_gmr(const PyGmm& gmm, py::handle inputs, double marginal_below, bool parallel_transport,
               double tolerance, int max_iterations, bool raise) {
  std::vector<int> indices;
  const unsigned mask = read_factors(inputs, manifold_of(gmm), "inputs", &indices);
  (void)split_of(manifold_of(gmm), mask, "GMR");
  const GmrOptions options = gmr_options(marginal_below, parallel_transport, tolerance, max_iterations, raise);
  return {gmm.gmm->gmr(mask, options), gmm.gmm, indices};
}

py::object gmr_predict(const PyGmr& self, py::handle values) {
  const ManifoldApi& in = self.gmr->input();
  const RowsArg x = read_rows(values, "values", in.ambient_dim(), points_of(in) + " (the inputs)");
  std::vector<GmrAnswer> answers;
  {
    py::gil_scoped_release release;
    answers = self.gmr->predict(x.rows);
  }
  return single_or_batch(to_batch(self.gmr->output(), std::move(answers)), x.single);
}

PyTaskParameters make_task_parameters(const PyManifold& manifold, py::handle a, py::handle b) {
  const ManifoldApi& m = manifold.get();
  const RowsArg matrix = read_matrix(a, "A", m.dim(), "a linear map of the tangent space at e");
  const RowsArg origin = read_row(b, "b", m.ambient_dim(), "the frame's origin, a point of " + m.key());
  return {m.task_parameters(matrix.data(), origin.data())};
}

py::object to_global(const PyTaskParameters& self, py::handle x) {
  const TaskParametersBase& t = *self.parameters;
  if (py::isinstance<PyGaussian>(x))
    return py::cast(PyGaussian{t.to_global(*x.cast<const PyGaussian&>().gaussian), std::nullopt, std::nullopt});
  if (py::isinstance<PyGmm>(x))
    return py::cast(PyGmm{t.to_global(*x.cast<const PyGmm&>().gmm), std::nullopt});
  const ManifoldApi& m = t.manifold();
  return per_point(m, x, m.ambient_dim(), false, [&](Rows p, double* o) { t.to_global(p, o); });
}

std::vector<TaskParametersPtr> read_frames(py::handle frames, const ManifoldApi& m) {
  if (!py::isinstance<py::sequence>(frames) || py::isinstance<py::str>(frames))
    throw py::type_error("frames: expected a list of riemlab.TaskParameters, got " +
                         py::repr(frames).cast<std::string>());
  std::vector<TaskParametersPtr> out;
  for (py::handle f : py::reinterpret_borrow<py::sequence>(frames)) {
    const std::string at = "frames[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<PyTaskParameters>(f))
      throw py::type_error(at + ": expected a riemlab.TaskParameters, got " + py::repr(f).cast<std::string>());
    out.push_back(f.cast<const PyTaskParameters&>().parameters);
    if (&out.back()->manifold() != &m)
      throw DimensionError(at + ": task parameters on " + out.back()->manifold().key() +
                           " for a model on " + m.key());
  }
  return out;
}

PyTpGmm make_tpgmm(py::handle local_models, py::handle inputs, double marginal_below,
                   bool parallel_transport, double tolerance, int max_iterations, bool raise,
                   bool product_parallel_transport) {
  if (!py::isinstance<py::sequence>(local_models) || py::isinstance<py::str>(local_models))
    throw py::type_error("local_models: expected a list of riemlab.GMM, one per frame");
  PyTpGmm out;
  for (py::handle g : py::reinterpret_borrow<py::sequence>(local_models)) {
    const std::string at = "local_models[" + std::to_string(out.local.size()) + "]";
    if (!py::isinstance<PyGmm>(g))
      throw py::type_error(at + ": expected a riemlab.GMM, got " + py::repr(g).cast<std::string>());
    out.local.push_back(g.cast<const PyGmm&>().gmm);
    if (&out.local.back()->manifold() != &out.local.front()->manifold())
      throw DimensionError(at + ": a GMM on " + out.local.back()->manifold().key() +
                           " among GMMs on " + out.local.front()->manifold().key());
  }
  if (out.local.empty()) throw DataError("TpGmm: no frames");
  out.manifold = &out.local.front()->manifold();
  out.mask = read_factors(inputs, *out.manifold, "inputs", &out.inputs);
  (void)split_of(*out.manifold, out.mask, "TpGmm");
  out.options.gmr = gmr_options(marginal_below, parallel_transport, tolerance, max_iterations, raise);
  out.options.product = gauss_newton(tolerance, max_iterations, raise);
  out.options.product_parallel_transport = product_parallel_transport;
  // Checks the options (GMR's) now rather than at the first reproduction.
  (void)out.local.front()->gmr(out.mask, out.options.gmr);
  return out;
}

// riemlab::TpGmm::reproduce, step by step through the erased objects: the frames' GMMs moved by
// (26)-(27), GMR in each frame at every input (19-25), the product of the frames' Gaussians at
// every input (12-15), with the same options and in the same order, so with the same numbers.
PyReproduction reproduce(const PyTpGmm& self, py::handle frames, py::handle inputs) {
  const std::vector<TaskParametersPtr> f = read_frames(frames, *self.manifold);
  if (f.size() != self.local.size())
    throw DimensionError("TpGmm: " + std::to_string(f.size()) + " task parameters for " +
                         std::to_string(self.local.size()) + " frames");
  const Split split = split_of(*self.manifold, self.mask, "TpGmm");
  const ManifoldApi& in = *split.input;
  const ManifoldApi& out_manifold = *split.output;
  const RowsArg x = read_rows(inputs, "inputs", in.ambient_dim(), points_of(in) + " (the inputs)");
  if (x.rows.rows == 0) throw DataError("TpGmm::reproduce: no inputs");
  std::vector<GmmPtr> global(f.size());
  std::vector<std::vector<GmrAnswer>> answers(f.size());
  std::vector<Estimated> products(x.rows.rows);
  {
    py::gil_scoped_release release;
    for (std::size_t j = 0; j < f.size(); ++j) global[j] = f[j]->to_global(*self.local[j]);
    for (std::size_t j = 0; j < f.size(); ++j)
      answers[j] = global[j]->gmr(self.mask, self.options.gmr)->predict(x.rows);
    const ProductSettings settings{self.options.product, self.options.product_parallel_transport,
                                   nullptr};
    std::vector<const GaussianBase*> factors(f.size());
    for (std::size_t s = 0; s < x.rows.rows; ++s) {
      for (std::size_t j = 0; j < f.size(); ++j) factors[j] = answers[j][s].gaussian.get();
      products[s] = out_manifold.product(factors, settings);
    }
  }
  PyReproduction r;
  for (GmmPtr& g : global) r.global_models.push_back({std::move(g), std::nullopt});
  for (auto& a : answers) r.frame_gmr.push_back(to_batch(out_manifold, std::move(a)));
  r.product = to_batch(out_manifold, std::move(products));
  return r;
}

py::array_t<double> priors_of(const PyGmm& g) {
  const std::vector<double> p = g.gmm->priors();
  return py::array_t<double>(static_cast<py::ssize_t>(p.size()), p.data());
}

constexpr const char* kGmmDoc = R"doc(A Gaussian mixture model on a manifold (Sec. III-C, the equation before (19)): P(x) = sum_k pi_k N_M(x; mu_k, Sigma_k).

GMM(manifold, priors, components) from priors (summing to 1 within 1e-6) and Gaussians, or fitted
by GMM.fit (EM). A fitted GMM has `.report`, the EmReport of its EM run.)doc";

}  // namespace

void bind_mixtures(py::module_& m) {
  py::class_<EmReport>(m, "EmReport",
                       "The report of an EM run: the average log-likelihood of every step (never "
                       "decreasing), the number of M steps, and why it stopped.")
      .def_property_readonly(
          "average_log_likelihood",
          [](const EmReport& r) {
            return py::array_t<double>(static_cast<py::ssize_t>(r.average_log_likelihood.size()),
                                       r.average_log_likelihood.data());
          },
          "L_0 (initial model) ... L of the returned model.")
      .def_readonly("steps", &EmReport::steps, "M steps in the returned model.")
      .def_property_readonly("stop", [](const EmReport& r) { return stop_name(r.stop); },
                             "'converged', 'step_cap' or 'likelihood_decreased'.")
      .def_property_readonly("converged", &EmReport::converged)
      .def_readonly("rejected_decrease", &EmReport::rejected_decrease,
                    "L_{s-1} - L_s of a rejected step (0 if none).")
      .def("__repr__", [](const EmReport& r) { return "EmReport(" + r.to_string() + ")"; });

  const Regularization shrinkage = Regularization::shrinkage(1e-3);
  py::class_<PyGmm>(m, "GMM", kGmmDoc)
      .def(py::init(&make_gmm), "manifold"_a, "priors"_a, "components"_a)
      .def_property_readonly("manifold", [](const PyGmm& g) { return manifold_object(manifold_of(g)); })
      .def_property_readonly("priors", &priors_of, "(K,) pi_k.")
      .def_property_readonly(
          "means",
          [](const PyGmm& g) {
            const int a = manifold_of(g).ambient_dim();
            py::array_t<double> out = new_rows(g.gmm->size(), a, false, "means");
            for (std::size_t k = 0; k < g.gmm->size(); ++k) g.gmm->component(k)->mean(data_of(out) + k * a);
            return out;
          },
          "(K, ambient_dim)")
      .def_property_readonly(
          "covariances",
          [](const PyGmm& g) {
            const int d = manifold_of(g).dim();
            py::array_t<double> out = new_matrices(g.gmm->size(), d, false);
            for (std::size_t k = 0; k < g.gmm->size(); ++k)
              g.gmm->component(k)->covariance(data_of(out) + k * d * d);
            return out;
          },
          "(K, dim, dim)")
      .def_property_readonly(
          "components",
          [](const PyGmm& g) {
            py::list out;
            for (std::size_t k = 0; k < g.gmm->size(); ++k) out.append(component(g, static_cast<py::ssize_t>(k)));
            return out;
          },
          "The K Gaussians.")
      .def_readonly("report", &PyGmm::report, "The EmReport of the EM run that fitted it, or None.")
      .def("__len__", [](const PyGmm& g) { return g.gmm->size(); })
      .def("__getitem__", &component, "k"_a)
      .def(
          "logpdf",
          [](const PyGmm& g, py::handle x) {
            return per_point(manifold_of(g), x, 1, true, [&](Rows p, double* o) { g.gmm->log_density(p, o); });
          },
          "x"_a, "log P(x) (log-sum-exp over the components) at every row of x.")
      .def(
          "predict_proba",
          [](const PyGmm& g, py::handle x) {
            return per_point(manifold_of(g), x, static_cast<int>(g.gmm->size()), false,
                             [&](Rows p, double* o) { g.gmm->responsibilities(p, o); });
          },
          "x"_a,
          "The responsibilities pi_k N_k(x) / P(x) of every component at every row of x: (N, K), "
          "rows summing to 1 (the E step of EM).")
      .def(
          "average_log_likelihood",
          [](const PyGmm& g, py::handle x) {
            const RowsArg p = read_rows(x, "x", manifold_of(g).ambient_dim(), points_of(manifold_of(g)));
            py::gil_scoped_release release;
            return g.gmm->average_log_likelihood(p.rows);
          },
          "x"_a, "(1/N) sum_n log P(x_n).")
      .def("em", &gmm_em, "x"_a, py::kw_only(), "tolerance"_a = 1e-5, "max_steps"_a = 100,
           "min_steps"_a = 5, "regularization"_a = shrinkage, "mle_tolerance"_a = 1e-10,
           "mle_max_iterations"_a = 100, "min_component_weight"_a = 1e-6,
           R"doc(EM from this model (Sec. III-C): E step with eq. (6), M step a weighted MLE per component (7).

Stops when |L_s - L_{s-1}| < tolerance after min_steps, at max_steps, or at a step that would lower
the average log-likelihood L (the best model is returned). Returns a new GMM with .report.
Raises DataError when a component loses its data (total responsibility < min_component_weight).)doc")
      .def("gmr", &make_gmr, "inputs"_a, py::kw_only(), "marginal_below"_a = 0.0,
           "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
           "raise_if_not_converged"_a = true, "riemlab.Gmr(self, inputs, ...).")
      .def_static("fit", &gmm_fit, "manifold"_a, "x"_a, "k"_a, py::kw_only(), "init"_a = "kmeans++",
                  "seed"_a = 0, "times"_a = py::none(), "time_factor"_a = py::none(),
                  "bins"_a = "closed", "tolerance"_a = 1e-5, "max_steps"_a = 100, "min_steps"_a = 5,
                  "regularization"_a = shrinkage, "mle_tolerance"_a = 1e-10,
                  "mle_max_iterations"_a = 100, "min_component_weight"_a = 1e-6,
                  "kmeans_max_iterations"_a = 100,
                  R"doc(A K-component GMM fitted to the rows of x by EM (Sec. III-C).

init: "kmeans++" (k-means++ seeding from std::mt19937_64(seed), Lloyd iterations with the
geodesic distance, then each cluster's MLE) or "time" (the toy example's: the time axis split into
k equal bins, each bin's MLE; times= gives the times, else the R1 factor time_factor, by default
the first R1 factor). Both initialisations use EM's regularization and mle_tolerance. Then EM as
GMM.em. The result has .report (EmReport: the average log-likelihood trace, steps, stop).)doc")
      .def_static("time_based", &gmm_time_based, "manifold"_a, "x"_a, "k"_a, py::kw_only(),
                  "times"_a = py::none(), "time_factor"_a = py::none(), "regularization"_a = shrinkage,
                  "bins"_a = "closed", "start"_a = py::none(), "tolerance"_a = 1e-10,
                  "max_iterations"_a = 100,
                  R"doc(The time-based initialisation (Sec. IV): the time range split into k equal bins, component k the regularised MLE (7) of bin k's points, priors 1/k.

bins: "closed" (the last bin holds t_max) or "reference" (every bin half-open, the reference
library's rule). start: where each bin's MLE starts (default the bin's first point).)doc")
      .def_static("kmeans", &gmm_kmeans, "manifold"_a, "x"_a, "k"_a, py::kw_only(), "seed"_a = 0,
                  "regularization"_a = shrinkage, "max_iterations"_a = 100, "tolerance"_a = 1e-10,
                  "The k-means++ initialisation: seeding from std::mt19937_64(seed), Lloyd "
                  "iterations with the geodesic distance and Karcher means, then each cluster's MLE.")
      .def("__repr__", [](const PyGmm& g) {
        return "riemlab.GMM(" + manifold_of(g).key() + ", K=" + std::to_string(g.gmm->size()) +
               (g.report ? ", " + g.report->to_string() : std::string()) + ")";
      });

  py::class_<PyGmr>(m, "Gmr",
                    R"doc(Gaussian mixture regression (eqs. 19-25): P(x_O | x_I) of a GMM on a product as one Gaussian.

Gmr(gmm, inputs): inputs the input factors (an index or an increasing list). h_i is proportional
to pi_i N(x_I; mu_i,I, Sigma_i,II) (eq. 21 with the priors); mu_O the iterated weighted mean of
the components' conditional means (16-18, 22-23); Sigma_O = sum_i h_i R_i Sigma_i,O|I R_i^T
(24-25). marginal_below: components with h_i below it contribute their output marginal (the
reference library uses 1e-5; 0 conditions all: exact).)doc")
      .def(py::init(&make_gmr), "gmm"_a, "inputs"_a, py::kw_only(), "marginal_below"_a = 0.0,
           "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
           "raise_if_not_converged"_a = true)
      .def_property_readonly("input", [](const PyGmr& g) { return manifold_object(g.gmr->input()); })
      .def_property_readonly("output", [](const PyGmr& g) { return manifold_object(g.gmr->output()); })
      .def_readonly("inputs", &PyGmr::inputs)
      .def("predict", &gmr_predict, "values"_a,
           R"doc(N(mu_O, Sigma_O) at every input: values are points of the input factors, (N, width) or one row.

Returns riemlab.Gaussians (means (N, ambient), covariances, responsibilities (N, K), reports of
the mean loop), or one Gaussian for one row.)doc");

  py::class_<PyTaskParameters>(m, "TaskParameters",
                               R"doc(Task parameters (A, b) of a frame of reference (eqs. 26-27).

A (dim, dim) acts on the tangent space at the origin e (a rotation, for a frame), b is the frame's
origin. A point or Gaussian given in the frame moves to the global frame by
mu_A,b = Exp_b(A Log_e(mu)) (26), Sigma_A,b = R (A Sigma A^T) R^T with R the transport
b -> mu_A,b (27). Raises DomainError for b off the manifold, DataError for a non-invertible A.)doc")
      .def(py::init(&make_task_parameters), "manifold"_a, "A"_a, "b"_a)
      .def_static(
          "translation",
          [](const PyManifold& manifold, py::handle b) {
            const ManifoldApi& mf = manifold.get();
            std::vector<double> identity(static_cast<std::size_t>(mf.dim() * mf.dim()), 0.0);
            for (int i = 0; i < mf.dim(); ++i) identity[i * mf.dim() + i] = 1.0;
            const RowsArg origin = read_row(b, "b", mf.ambient_dim(), "a point of " + mf.key());
            return PyTaskParameters{mf.task_parameters(identity.data(), origin.data())};
          },
          "manifold"_a, "b"_a, "The frame at b with A = I.")
      .def_property_readonly("manifold", [](const PyTaskParameters& t) { return manifold_object(t.parameters->manifold()); })
      .def_property_readonly("A", [](const PyTaskParameters& t) {
        py::array_t<double> out = new_matrices(1, t.parameters->manifold().dim(), true);
        t.parameters->a(data_of(out));
        return out;
      })
      .def_property_readonly("b", [](const PyTaskParameters& t) {
        py::array_t<double> out = new_rows(1, t.parameters->manifold().ambient_dim(), true, "b");
        t.parameters->b(data_of(out));
        return out;
      })
      .def("to_global", &to_global, "x"_a,
           "Local -> global: points (eq. 26), a Gaussian (26-27) or a GMM (every component; priors "
           "unchanged).")
      .def(
          "to_local",
          [](const PyTaskParameters& self, py::handle x) {
            const ManifoldApi& mf = self.parameters->manifold();
            return per_point(mf, x, mf.ambient_dim(), false,
                             [&](Rows p, double* o) { self.parameters->to_local(p, o); });
          },
          "x"_a, "Global -> local for points: Exp_e(A^-1 Log_b(x)), the inverse of eq. (26).");

  py::class_<PyReproduction>(m, "Reproduction",
                             "What TpGmm.reproduce returns: the moved GMMs, GMR in every frame, and "
                             "their product at every input (the reproduction).")
      .def_readonly("global_models", &PyReproduction::global_models, "[frame]: the GMMs moved by (26)-(27).")
      .def_readonly("frame_gmr", &PyReproduction::frame_gmr, "[frame]: riemlab.Gaussians, GMR at every input.")
      .def_readonly("product", &PyReproduction::product, "riemlab.Gaussians: the product of the frames' Gaussians at every input.");

  py::class_<PyTpGmm>(m, "TpGmm",
                      R"doc(Task-parameterized GMM (Sec. III-D, IV): one GMM per frame, in that frame's local coordinates.

TpGmm(local_models, inputs): reproduce(frames, values) moves each frame's GMM by its task
parameters (26-27), runs GMR in every frame at every input (19-25), and multiplies the frames'
Gaussians at every input (12-15): as riemlab::TpGmm::reproduce, with the same numbers.
tolerance and max_iterations apply to every Gauss-Newton loop (conditioning, GMR mean, product).)doc")
      .def(py::init(&make_tpgmm), "local_models"_a, "inputs"_a, py::kw_only(), "marginal_below"_a = 0.0,
           "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
           "raise_if_not_converged"_a = true, "product_parallel_transport"_a = true)
      .def_property_readonly("frames", [](const PyTpGmm& t) { return t.local.size(); })
      .def_property_readonly("local_models", [](const PyTpGmm& t) {
        std::vector<PyGmm> out;
        for (const GmmPtr& g : t.local) out.push_back({g, std::nullopt});
        return out;
      })
      .def_readonly("inputs", &PyTpGmm::inputs)
      .def(
          "global_models",
          [](const PyTpGmm& t, py::handle frames) {
            const std::vector<TaskParametersPtr> f = read_frames(frames, *t.manifold);
            if (f.size() != t.local.size())
              throw DimensionError("TpGmm: " + std::to_string(f.size()) + " task parameters for " +
                                   std::to_string(t.local.size()) + " frames");
            std::vector<PyGmm> out;
            for (std::size_t j = 0; j < f.size(); ++j) out.push_back({f[j]->to_global(*t.local[j]), std::nullopt});
            return out;
          },
          "frames"_a, "The frames' GMMs moved by their task parameters (26-27).")
      .def("reproduce", &reproduce, "frames"_a, "values"_a,
           "GMR in every frame at every input and the product of the frames' Gaussians (the "
           "reproduction): a riemlab.Reproduction.");
}

}  // namespace riemlab::python
