// riemlab.GMM on any manifold (Sec. III-C, the equation before (19); engine/mixture/gmm.hpp): its
// parameters and densities over numpy batches. Fitting (EM and its initialisations) is added by
// bind_gmm_fitting.cpp, GMR by bind_gmr.cpp.
#include <pybind11/stl.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"
#include "python/src/row_errors.hpp"

namespace riemlab::python {

void add_fitting(py::class_<PyGmm>& cls);     // bind_gmm_fitting.cpp
void add_regression(py::class_<PyGmm>& cls);  // bind_gmr.cpp
void add_model_file(py::class_<PyGmm>& cls);  // bind_model_file.cpp

namespace {

using namespace pybind11::literals;

PyGaussian gmm_component(const PyGmm& g, py::ssize_t k) {
  const auto n = static_cast<py::ssize_t>(g.gmm->size());
  if (k < 0) k += n;
  if (k < 0 || k >= n)
    throw py::index_error("component index out of range for " + std::to_string(n));
  return gaussian_object(Gaussian<Manifold>(g.gmm->component(static_cast<std::size_t>(k))));
}

PyGmm make_gmm(const PyManifold& manifold, py::handle priors, py::handle components) {
  const RowsArg p = read_vector(priors, "priors", -1, "one prior per component");
  std::vector<GaussianPtr> keep;
  const std::vector<const Gaussian<Manifold>*> list =
      read_gaussians(components, "components", keep);
  std::vector<Gaussian<Manifold>> copies;
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!(list[k]->manifold() == manifold.manifold))
      throw DimensionError("components[" + std::to_string(k) + "]: a Gaussian on " +
                           list[k]->manifold().key() + " for a GMM on " + manifold.manifold.key());
    copies.push_back(*list[k]);
  }
  const std::span<const double> pi = p.numbers();
  return {std::make_shared<const Gmm<Manifold>>(std::vector<double>(pi.begin(), pi.end()),
                                                std::move(copies)),
          std::nullopt};
}

// f(points, out) over the rows of x into an (N, width) array (a float per row when scalar);
// one row gives (width,) or a float.
template <class F>
py::object gmm_per_point(const PyGmm& g, py::handle x, int width, bool scalar, F&& f) {
  const Manifold& m = g.gmm->manifold();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  py::array_t<double> out =
      scalar ? new_vector(points.n) : new_rows(points.n, width, points.single, "the result");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    const auto p = points.columns();
    for (Eigen::Index i = 0; i < p.cols(); ++i) f(p.col(i), o + i * width, i);
  }
  if (scalar && points.single) return py::float_(o[0]);
  return out;
}

py::object gmm_logpdf(const PyGmm& g, py::handle x) {
  return gmm_per_point(g, x, 1, true, [&](const auto& p, double* o, Eigen::Index i) {
    *o = indexed("GMM logpdf", "point", static_cast<std::size_t>(i),
                 [&] { return g.gmm->log_density(p); });
  });
}

// Gmm::log_joint, normalised: the responsibilities pi_k N_k(x) / P(x) of every component.
py::object gmm_predict_proba(const PyGmm& g, py::handle x) {
  const int k = static_cast<int>(g.gmm->size());
  return gmm_per_point(g, x, k, false, [&](const auto& p, double* o, Eigen::Index i) {
    const std::span<double> h(o, static_cast<std::size_t>(k));
    const double total = indexed("GMM predict_proba", "point", static_cast<std::size_t>(i),
                                 [&] { return g.gmm->log_joint(p, h); });
    for (double& v : h) v = std::exp(v - total);
  });
}

double gmm_average_log_likelihood(const PyGmm& g, py::handle x) {
  const RowsArg p =
      read_rows(x, "x", g.gmm->manifold().ambient_dim(), points_of(g.gmm->manifold()));
  py::gil_scoped_release release;
  return g.gmm->average_log_likelihood(p.columns());
}

py::array_t<double> gmm_means(const PyGmm& g) {
  const int a = g.gmm->manifold().ambient_dim();
  py::array_t<double> out = new_rows(g.gmm->size(), a, false, "means");
  auto y = columns_of(out, a, g.gmm->size());
  for (std::size_t k = 0; k < g.gmm->size(); ++k)
    y.col(static_cast<Eigen::Index>(k)) = g.gmm->component(k).mean();
  return out;
}

py::array_t<double> gmm_covariances(const PyGmm& g) {
  const int d = g.gmm->manifold().dim();
  py::array_t<double> out = new_matrices(g.gmm->size(), d, false);
  for (std::size_t k = 0; k < g.gmm->size(); ++k)
    put_matrix(g.gmm->component(k).covariance(), data_of(out) + k * d * d);
  return out;
}

py::list gmm_components(const PyGmm& g) {
  py::list out;
  for (std::size_t k = 0; k < g.gmm->size(); ++k)
    out.append(gmm_component(g, static_cast<py::ssize_t>(k)));
  return out;
}

std::string gmm_repr(const PyGmm& g) {
  return "riemlab.GMM(" + g.gmm->manifold().key() + ", K=" + std::to_string(g.gmm->size()) +
         (g.report ? ", " + g.report->to_string() : std::string()) + ")";
}

constexpr const char* kGmmDoc =
    R"doc(A Gaussian mixture model on a manifold (Sec. III-C, the equation before (19)): P(x) = sum_k pi_k N_M(x; mu_k, Sigma_k).

GMM(manifold, priors, components) from priors (summing to 1 within 1e-6) and Gaussians, or fitted
by GMM.fit (EM). A fitted GMM has `.report`, the EmReport of its EM run. GMM.save(path) and
GMM.load(path) write and read the model file of `riemlab fit`.)doc";

}  // namespace

void bind_gmm(py::module_& m) {
  py::class_<PyGmm> cls(m, "GMM", kGmmDoc);
  cls.def(py::init(&make_gmm), "manifold"_a, "priors"_a, "components"_a)
      .def_property_readonly("manifold",
                             [](const PyGmm& g) { return PyManifold{g.gmm->manifold()}; })
      .def_property_readonly(
          "priors",
          [](const PyGmm& g) {
            return py::array_t<double>(static_cast<py::ssize_t>(g.gmm->size()),
                                       g.gmm->priors().data());
          },
          "(K,) pi_k.")
      .def_property_readonly("means", &gmm_means, "(K, ambient_dim)")
      .def_property_readonly("covariances", &gmm_covariances, "(K, dim, dim)")
      .def_property_readonly("components", &gmm_components, "The K Gaussians.")
      .def_readonly("report", &PyGmm::report, "The EmReport of the EM run that fitted it, or None.")
      .def("__len__", [](const PyGmm& g) { return g.gmm->size(); })
      .def("__getitem__", &gmm_component, "k"_a)
      .def("logpdf", &gmm_logpdf, "x"_a,
           "log P(x) (log-sum-exp over the components) at every row of x.")
      .def("predict_proba", &gmm_predict_proba, "x"_a,
           "The responsibilities pi_k N_k(x) / P(x) of every component at every row of x: (N, K), "
           "rows summing to 1 (the E step of EM).")
      .def("average_log_likelihood", &gmm_average_log_likelihood, "x"_a, "(1/N) sum_n log P(x_n).")
      .def("__repr__", &gmm_repr);
  add_fitting(cls);
  add_regression(cls);
  add_model_file(cls);
}

}  // namespace riemlab::python
