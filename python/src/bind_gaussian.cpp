// riemlab.Gaussian, the Riemannian Gaussian of eq. (6) on any manifold (Gaussian<Manifold>): its
// parameters, densities over numpy batches (engine/gaussian/batch.hpp), samples and transport.
// Its Gauss-Newton operations are added by bind_estimates.cpp (MLE) and bind_conditioning.cpp.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "engine/errors.hpp"
#include "engine/gaussian/batch.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {

void add_estimates(py::class_<PyGaussian>& cls);     // bind_estimates.cpp
void add_conditioning(py::class_<PyGaussian>& cls);  // bind_conditioning.cpp

namespace {

using namespace pybind11::literals;

PyGaussian make_gaussian(const PyManifold& manifold, py::handle mean, py::handle covariance) {
  const Manifold& m = manifold.manifold;
  const RowsArg mu = read_row(mean, "mean", m.ambient_dim(), a_point_of(m));
  const RowsArg sigma = read_matrix(covariance, "covariance", m.dim(),
                                    "a covariance in the tangent space at the mean");
  return gaussian_object(Gaussian<Manifold>(m, mu.vector(), sigma.matrix()));
}

// f(points, out) over the rows of x (out an (N,) vector); a float for one row, else (N,).
template <class F>
py::object gaussian_per_point(const Gaussian<Manifold>& g, py::handle x, F&& f) {
  const Manifold& m = g.manifold();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  py::array_t<double> out = new_vector(points.n);
  Eigen::Map<Eigen::VectorXd> o(data_of(out), static_cast<Eigen::Index>(points.n));
  {
    py::gil_scoped_release release;
    f(points.columns(), o);
  }
  if (points.single) return py::float_(o[0]);
  return out;
}

py::object gaussian_logpdf(const PyGaussian& g, py::handle x, py::handle threads) {
  const BatchOptions options{read_threads(threads)};
  return gaussian_per_point(*g.gaussian, x,
                   [&](const auto& p, auto& o) { log_density_many(*g.gaussian, p, o, options); });
}

// Gaussian::density is std::exp(log_density(x)).
py::object gaussian_pdf(const PyGaussian& g, py::handle x, py::handle threads) {
  const BatchOptions options{read_threads(threads)};
  return gaussian_per_point(*g.gaussian, x, [&](const auto& p, auto& o) {
    log_density_many(*g.gaussian, p, o, options);
    for (Eigen::Index i = 0; i < o.size(); ++i) o[i] = std::exp(o[i]);
  });
}

py::object gaussian_mahalanobis(const PyGaussian& g, py::handle x, py::handle threads) {
  const BatchOptions options{read_threads(threads)};
  return gaussian_per_point(*g.gaussian, x, [&](const auto& p, auto& o) {
    mahalanobis_squared_many(*g.gaussian, p, o, options);
  });
}

// n calls of Gaussian::sample(rng) on one std::mt19937_64(seed), as a C++ caller draws them.
py::array_t<double> gaussian_sample(const PyGaussian& self, py::handle n, py::handle seed) {
  const Gaussian<Manifold>& g = *self.gaussian;
  const auto count =
      static_cast<std::size_t>(read_integer(n, "n", 0, std::numeric_limits<std::int64_t>::max()));
  const std::uint64_t s = read_seed(seed, "seed");
  py::array_t<double> out = new_rows(count, g.manifold().ambient_dim(), false, "sample(n)");
  auto y = columns_of(out, g.manifold().ambient_dim(), count);
  py::gil_scoped_release release;
  std::mt19937_64 rng(s);
  for (Eigen::Index i = 0; i < y.cols(); ++i) y.col(i) = g.sample(rng);
  return out;
}

PyGaussian gaussian_transported_to(const PyGaussian& g, py::handle mean) {
  const Manifold& m = g.gaussian->manifold();
  const RowsArg mu = read_row(mean, "mean", m.ambient_dim(), a_point_of(m));
  return gaussian_object(g.gaussian->transported_to(mu.vector()));
}

py::object gaussian_responsibilities(const PyGaussian& g) {
  if (!g.responsibilities) return py::none();
  return py::array_t<double>(static_cast<py::ssize_t>(g.responsibilities->size()),
                             g.responsibilities->data());
}

std::string gaussian_repr(const PyGaussian& g) {
  std::string out =
      "riemlab.Gaussian(" + g.gaussian->manifold().key() + ", mean=" + format(g.gaussian->mean());
  if (g.report) out += ", " + g.report->to_string();
  return out + ")";
}

constexpr const char* kGaussianDoc =
    R"doc(A Riemannian Gaussian, eq. (6): N_M(x; mu, Sigma) = ((2 pi)^d |Sigma|)^(-1/2) exp(-1/2 Log_mu(x)^T Sigma^-1 Log_mu(x)).

Gaussian(manifold, mean, covariance): mean a point (on a sphere its norm must be 1 within 1e-6; it
is then normalised exactly), covariance a symmetric positive definite (dim, dim) matrix in the
tangent space at the mean (eq. 5 basis). Raises DomainError or CovarianceError.

A Gaussian returned by an iterative operation (mle, product, condition, GMR) has `.report`, the
convergence report of its Gauss-Newton loop; others have report None.)doc";

constexpr const char* kLogpdfDoc =
    R"doc(log N_M(x; mu, Sigma), eq. (6), at every row of x (the batch kernel of engine/gaussian/batch.hpp).

A float for one point, else (N,). threads: 1, k, or 0 for automatic (same results).
Raises DomainError for a point off the manifold or at the cut locus of the mean.)doc";

constexpr const char* kSampleDoc =
    R"doc(n points Exp_mu(L z), z ~ N(0, I), Sigma = L L^T, as (n, ambient_dim).

Drawn in order from one std::mt19937_64(seed) exactly as the C++ Gaussian::sample(rng) is called
n times, so the same seed gives the same points in C++ and Python. Raises MemoryError for an n
whose result would not fit in half of the machine's memory.)doc";

void bind_gaussian_parameters(py::class_<PyGaussian>& cls) {
  cls.def(py::init(&make_gaussian), "manifold"_a, "mean"_a, "covariance"_a)
      .def_property_readonly("manifold",
                             [](const PyGaussian& g) { return PyManifold{g.gaussian->manifold()}; })
      .def_property_readonly(
          "mean", [](const PyGaussian& g) { return vector_array(g.gaussian->mean(), "mean"); },
          "mu, a point (a copy).")
      .def_property_readonly(
          "covariance", [](const PyGaussian& g) { return matrix_array(g.gaussian->covariance()); },
          "Sigma, (dim, dim), in the tangent space at the mean (a copy).")
      .def_property_readonly(
          "precision", [](const PyGaussian& g) { return matrix_array(g.gaussian->precision()); },
          "Sigma^-1.")
      .def_property_readonly(
          "log_normalizer", [](const PyGaussian& g) { return g.gaussian->log_normalizer(); },
          "log of ((2 pi)^d |Sigma|)^(-1/2), the constant term of eq. (6).")
      .def_readonly("report", &PyGaussian::report,
                    "The ConvergenceReport of the loop that produced this Gaussian, or None.")
      .def_property_readonly(
          "responsibilities", &gaussian_responsibilities,
          "For a GMR prediction: the responsibilities h_i of eq. (21); else None.")
      .def("__repr__", &gaussian_repr);
}

void bind_gaussian_densities(py::class_<PyGaussian>& cls) {
  cls.def("logpdf", &gaussian_logpdf, "x"_a, py::kw_only(), "threads"_a = 1, kLogpdfDoc)
      .def("pdf", &gaussian_pdf, "x"_a, py::kw_only(), "threads"_a = 1,
           "N_M(x; mu, Sigma), eq. (6): exp(gaussian_logpdf(x)).")
      .def("mahalanobis_squared", &gaussian_mahalanobis, "x"_a, py::kw_only(), "threads"_a = 1,
           "Log_mu(x)^T Sigma^-1 Log_mu(x) at every row of x.")
      .def("sample", &gaussian_sample, "n"_a, "seed"_a = 0, kSampleDoc)
      .def(
          "transported_to", &gaussian_transported_to, "mean"_a,
          "The same covariance moved by parallel transport to a new mean: R Sigma R^T (eqs. 15, 27).");
}

}  // namespace

void bind_gaussian(py::module_& m) {
  py::class_<PyGaussian> cls(m, "Gaussian", kGaussianDoc);
  bind_gaussian_parameters(cls);
  bind_gaussian_densities(cls);
  add_estimates(cls);
  add_conditioning(cls);
}

}  // namespace riemlab::python
