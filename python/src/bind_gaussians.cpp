// riemlab.Gaussian (eq. 6) and its Gauss-Newton operations: MLE (7), product (12-15),
// conditioning (16-18), marginals; riemlab.Gaussians, riemlab.ConvergenceReport,
// riemlab.Regularization.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {

// Shared with bind_mixtures.cpp.
Regularization read_regularization(py::handle value, const char* name);

namespace {

using namespace pybind11::literals;

constexpr std::int64_t kMaxCount = std::numeric_limits<std::int64_t>::max();

py::array_t<double> mean_of(const GaussianBase& g) {
  py::array_t<double> out = new_rows(1, g.manifold().ambient_dim(), true, "mean");
  g.mean(data_of(out));
  return out;
}
py::array_t<double> covariance_of(const GaussianBase& g) {
  py::array_t<double> out = new_matrices(1, g.manifold().dim(), true);
  g.covariance(data_of(out));
  return out;
}

PyGaussian make_gaussian(const PyManifold& manifold, py::handle mean, py::handle covariance) {
  const ManifoldApi& m = manifold.get();
  const RowsArg mu = read_row(mean, "mean", m.ambient_dim(), "a point of " + m.key());
  const RowsArg sigma = read_matrix(covariance, "covariance", m.dim(),
                                    "a covariance in the tangent space at the mean");
  return {m.gaussian(mu.data(), sigma.data()), std::nullopt, std::nullopt};
}

// f(points, out) over the rows of x; a float for one row, else (N,).
template <class F>
py::object per_point(const GaussianBase& g, py::handle x, F&& f) {
  const ManifoldApi& m = g.manifold();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  py::array_t<double> out = new_vector(points.rows.rows);
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    f(points.rows, o);
  }
  if (points.single) return py::float_(o[0]);
  return out;
}

int read_threads(py::handle threads) {
  return static_cast<int>(read_integer(threads, "threads", 0, 256));
}

py::array_t<double> sample(const PyGaussian& self, py::handle n, py::handle seed) {
  const GaussianBase& g = *self.gaussian;
  const auto count = static_cast<std::size_t>(read_integer(n, "n", 0, kMaxCount));
  const std::uint64_t s = read_seed(seed, "seed");
  py::array_t<double> out = new_rows(count, g.manifold().ambient_dim(), false, "sample(n)");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    g.sample(count, s, o);
  }
  return out;
}

py::object condition(const PyGaussian& self, py::handle inputs, py::handle values,
                     bool parallel_transport, double tolerance, int max_iterations, bool raise) {
  const GaussianBase& g = *self.gaussian;
  const ManifoldApi& m = g.manifold();
  const unsigned mask = read_factors(inputs, m, "inputs");
  const Split split = split_of(m, mask, "condition");
  const ManifoldApi& in = *split.input;
  const ManifoldApi& out = *split.output;
  const RowsArg x = read_rows(values, "values", in.ambient_dim(), points_of(in) + " (the inputs)");
  const ConditionOptions options{gauss_newton(tolerance, max_iterations, raise), parallel_transport};
  std::vector<Estimated> estimates;
  {
    py::gil_scoped_release release;
    estimates = g.condition(mask, x.rows, options);
  }
  return single_or_batch(to_batch(out, std::move(estimates)), x.single);
}

PyGaussian mle(const PyManifold& manifold, py::handle x, py::handle weights,
               py::handle regularization, double tolerance, int max_iterations, bool raise,
               py::handle initial) {
  const ManifoldApi& m = manifold.get();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  std::optional<RowsArg> w, start;
  if (!weights.is_none())
    w = read_vector(weights, "weights", static_cast<std::ptrdiff_t>(points.rows.rows),
                    "one weight per point");
  if (!initial.is_none()) start = read_row(initial, "initial", m.ambient_dim(), "a point of " + m.key());
  const MleSettings settings{gauss_newton(tolerance, max_iterations, raise),
                             read_regularization(regularization, "regularization"),
                             start ? start->data() : nullptr};
  Estimated e;
  {
    py::gil_scoped_release release;
    e = m.mle(points.rows, w ? w->data() : nullptr, settings);
  }
  return {std::move(e.gaussian), std::move(e.report), std::nullopt};
}

PyGaussian product(py::handle gaussians, bool parallel_transport, double tolerance,
                   int max_iterations, bool raise, py::handle initial) {
  std::vector<GaussianPtr> keep;
  const std::vector<const GaussianBase*> factors = read_gaussians(gaussians, "gaussians", keep);
  if (factors.empty()) throw DataError("product: no Gaussians to multiply");
  const ManifoldApi& m = factors.front()->manifold();
  std::optional<RowsArg> start;
  if (!initial.is_none()) start = read_row(initial, "initial", m.ambient_dim(), "a point of " + m.key());
  const ProductSettings settings{gauss_newton(tolerance, max_iterations, raise), parallel_transport,
                                 start ? start->data() : nullptr};
  Estimated e;
  {
    py::gil_scoped_release release;
    e = m.product(factors, settings);
  }
  return {std::move(e.gaussian), std::move(e.report), std::nullopt};
}

py::object product_log_likelihood(py::handle gaussians, py::handle x) {
  std::vector<GaussianPtr> keep;
  const std::vector<const GaussianBase*> factors = read_gaussians(gaussians, "gaussians", keep);
  if (factors.empty()) throw DataError("product_log_likelihood: no Gaussians");
  const ManifoldApi& m = factors.front()->manifold();
  return per_point(*factors.front(), x, [&](Rows points, double* out) {
    m.product_log_likelihood(factors, points, out);
  });
}

std::string report_text(const ConvergenceReport& r) { return "ConvergenceReport(" + r.to_string() + ")"; }

std::string gaussian_repr(const PyGaussian& g) {
  std::string out = "riemlab.Gaussian(" + g.gaussian->manifold().key() + ", mean=";
  std::vector<double> mu(g.gaussian->manifold().ambient_dim());
  g.gaussian->mean(mu.data());
  out += format(Eigen::Map<const Eigen::VectorXd>(mu.data(), static_cast<Eigen::Index>(mu.size())));
  if (g.report) out += ", " + g.report->to_string();
  return out + ")";
}

// ---- riemlab.Gaussians --------------------------------------------------------------------------

PyGaussian item(const PyGaussians& b, py::ssize_t i) {
  const auto n = static_cast<py::ssize_t>(b.gaussians.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error("index out of range for " + std::to_string(n) + " Gaussians");
  PyGaussian g{b.gaussians[i], std::nullopt, std::nullopt};
  if (!b.reports.empty()) g.report = b.reports[i];
  if (!b.responsibilities.empty()) g.responsibilities = b.responsibilities[i];
  return g;
}

py::array_t<double> means_of(const PyGaussians& b) {
  const int a = b.manifold->ambient_dim();
  py::array_t<double> out = new_rows(b.gaussians.size(), a, false, "means");
  double* o = data_of(out);
  for (std::size_t i = 0; i < b.gaussians.size(); ++i) b.gaussians[i]->mean(o + i * a);
  return out;
}

py::array_t<double> covariances_of(const PyGaussians& b) {
  const int d = b.manifold->dim();
  py::array_t<double> out = new_matrices(b.gaussians.size(), d, false);
  double* o = data_of(out);
  for (std::size_t i = 0; i < b.gaussians.size(); ++i) b.gaussians[i]->covariance(o + i * d * d);
  return out;
}

template <class T, class F>
py::array_t<T> report_field(const PyGaussians& b, F&& f) {
  py::array_t<T> out(static_cast<py::ssize_t>(b.reports.size()));
  T* o = out.mutable_data();
  for (std::size_t i = 0; i < b.reports.size(); ++i) o[i] = f(b.reports[i]);
  return out;
}

constexpr const char* kGaussianDoc = R"doc(A Riemannian Gaussian, eq. (6): N_M(x; mu, Sigma) = ((2 pi)^d |Sigma|)^(-1/2) exp(-1/2 Log_mu(x)^T Sigma^-1 Log_mu(x)).

Gaussian(manifold, mean, covariance): mean a point (on a sphere its norm must be 1 within 1e-6; it
is then normalised exactly), covariance a symmetric positive definite (dim, dim) matrix in the
tangent space at the mean (eq. 5 basis). Raises DomainError or CovarianceError.

A Gaussian returned by an iterative operation (mle, product, condition, GMR) has `.report`, the
convergence report of its Gauss-Newton loop; others have report None.)doc";

}  // namespace

Regularization read_regularization(py::handle value, const char* name) {
  if (value.is_none()) return Regularization::none();
  if (!py::isinstance<Regularization>(value))
    throw py::type_error(std::string(name) + ": expected a riemlab.Regularization or None, got " +
                         py::repr(value).cast<std::string>());
  return value.cast<Regularization>();
}

void bind_gaussians(py::module_& m) {
  py::class_<ConvergenceReport>(m, "ConvergenceReport",
                                "The report of a Gauss-Newton loop (eqs. 8-11): iterations, final "
                                "|Delta|, converged, and |Delta| of every step.")
      .def_readonly("iterations", &ConvergenceReport::iterations, "Gauss-Newton steps taken.")
      .def_readonly("final_step", &ConvergenceReport::final_step, "|Delta| of the last step.")
      .def_readonly("converged", &ConvergenceReport::converged,
                    "Whether |Delta| fell below the tolerance within the iteration cap.")
      .def_readonly("steps", &ConvergenceReport::steps, "|Delta| of every step, in order.")
      .def("__repr__", &report_text);

  py::class_<Regularization>(m, "Regularization",
                             "How a covariance estimate is kept away from singular: none(), "
                             "shrinkage(l) = (1 - l) Sigma + l diag(Sigma), min_eigenvalue(l) = "
                             "Sigma + l I.")
      .def_static("none", &Regularization::none)
      .def_static(
          "shrinkage",
          [](double l) {
            if (!(l >= 0.0 && l <= 1.0))
              throw py::value_error("Regularization.shrinkage: expected l in [0, 1], got " + format(l));
            return Regularization::shrinkage(l);
          },
          "l"_a)
      .def_static(
          "min_eigenvalue",
          [](double l) {
            if (!(l >= 0.0 && std::isfinite(l)))
              throw py::value_error("Regularization.min_eigenvalue: expected a finite l >= 0, got " +
                                    format(l));
            return Regularization::min_eigenvalue(l);
          },
          "l"_a)
      .def_property_readonly("kind",
                             [](const Regularization& r) {
                               return r.kind == Regularization::Kind::None        ? "none"
                                      : r.kind == Regularization::Kind::Shrinkage ? "shrinkage"
                                                                                  : "min_eigenvalue";
                             })
      .def_readonly("amount", &Regularization::lambda, "lambda")
      .def("__repr__", [](const Regularization& r) {
        switch (r.kind) {
          case Regularization::Kind::None: return std::string("riemlab.Regularization.none()");
          case Regularization::Kind::Shrinkage:
            return "riemlab.Regularization.shrinkage(" + format(r.lambda) + ")";
          case Regularization::Kind::MinEigenvalue:
            return "riemlab.Regularization.min_eigenvalue(" + format(r.lambda) + ")";
        }
        return std::string();
      });

  py::class_<PyGaussian>(m, "Gaussian", kGaussianDoc)
      .def(py::init(&make_gaussian), "manifold"_a, "mean"_a, "covariance"_a)
      .def_property_readonly("manifold",
                             [](const PyGaussian& g) { return manifold_object(g.gaussian->manifold()); })
      .def_property_readonly("mean", [](const PyGaussian& g) { return mean_of(*g.gaussian); },
                             "mu, a point (a copy).")
      .def_property_readonly("covariance",
                             [](const PyGaussian& g) { return covariance_of(*g.gaussian); },
                             "Sigma, (dim, dim), in the tangent space at the mean (a copy).")
      .def_property_readonly(
          "precision",
          [](const PyGaussian& g) {
            py::array_t<double> out = new_matrices(1, g.gaussian->manifold().dim(), true);
            g.gaussian->precision(data_of(out));
            return out;
          },
          "Sigma^-1.")
      .def_property_readonly("log_normalizer",
                             [](const PyGaussian& g) { return g.gaussian->log_normalizer(); },
                             "log of ((2 pi)^d |Sigma|)^(-1/2), the constant term of eq. (6).")
      .def_readonly("report", &PyGaussian::report,
                    "The ConvergenceReport of the loop that produced this Gaussian, or None.")
      .def_property_readonly(
          "responsibilities",
          [](const PyGaussian& g) -> py::object {
            if (!g.responsibilities) return py::none();
            return py::array_t<double>(static_cast<py::ssize_t>(g.responsibilities->size()),
                                       g.responsibilities->data());
          },
          "For a GMR prediction: the responsibilities h_i of eq. (21); else None.")
      .def(
          "logpdf",
          [](const PyGaussian& g, py::handle x, py::handle threads) {
            const int t = read_threads(threads);
            return per_point(*g.gaussian, x, [&](Rows p, double* o) { g.gaussian->log_density(p, o, t); });
          },
          "x"_a, py::kw_only(), "threads"_a = 1,
          R"doc(log N_M(x; mu, Sigma), eq. (6), at every row of x (the batch kernel of engine/gaussian/batch.hpp).

A float for one point, else (N,). threads: 1, k, or 0 for automatic (same results).
Raises DomainError for a point off the manifold or at the cut locus of the mean.)doc")
      .def(
          "pdf",
          [](const PyGaussian& g, py::handle x, py::handle threads) {
            const int t = read_threads(threads);
            return per_point(*g.gaussian, x, [&](Rows p, double* o) { g.gaussian->density(p, o, t); });
          },
          "x"_a, py::kw_only(), "threads"_a = 1, "N_M(x; mu, Sigma), eq. (6): exp(logpdf(x)).")
      .def(
          "mahalanobis_squared",
          [](const PyGaussian& g, py::handle x, py::handle threads) {
            const int t = read_threads(threads);
            return per_point(*g.gaussian, x,
                             [&](Rows p, double* o) { g.gaussian->mahalanobis_squared(p, o, t); });
          },
          "x"_a, py::kw_only(), "threads"_a = 1, "Log_mu(x)^T Sigma^-1 Log_mu(x) at every row of x.")
      .def("sample", &sample, "n"_a, "seed"_a = 0,
           R"doc(n points Exp_mu(L z), z ~ N(0, I), Sigma = L L^T, as (n, ambient_dim).

Drawn in order from one std::mt19937_64(seed) exactly as the C++ Gaussian::sample(rng) is called
n times, so the same seed gives the same points in C++ and Python. Raises MemoryError for an n
whose result would not fit in half of the machine's memory.)doc")
      .def(
          "transported_to",
          [](const PyGaussian& g, py::handle mean) {
            const ManifoldApi& m = g.gaussian->manifold();
            const RowsArg mu = read_row(mean, "mean", m.ambient_dim(), "a point of " + m.key());
            return PyGaussian{g.gaussian->transported_to(mu.data()), std::nullopt, std::nullopt};
          },
          "mean"_a,
          "The same covariance moved by parallel transport to a new mean: R Sigma R^T (eqs. 15, 27).")
      .def(
          "marginal",
          [](const PyGaussian& g, py::handle factors) {
            const unsigned mask = read_factors(factors, g.gaussian->manifold(), "factors");
            (void)sub_manifold(g.gaussian->manifold(), mask);  // a clear error if unsupported
            return PyGaussian{g.gaussian->marginal(mask), std::nullopt, std::nullopt};
          },
          "factors"_a,
          "The marginal of some factors of a product (an index or an increasing list of them): "
          "their mean parts and covariance block, a Gaussian on the sub-product.")
      .def("condition", &condition, "inputs"_a, "values"_a, py::kw_only(),
           "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
           "raise_if_not_converged"_a = true,
           R"doc(The conditional N(x_O | x_I) on a product, eqs. (16)-(18) (Table II row 3), by Gauss-Newton.

inputs: the input factors (an index or an increasing list); the others are the output.
values: points of the input factors' sub-product, (N, width) or one row. Returns a Gaussian on
the output factors (with .report) for one row, else a riemlab.Gaussians of N.
parallel_transport=False uses Lambda in place of Lambda|| (previous work, Fig. 9); it can fail to
converge: raise_if_not_converged=False then returns the last iterate with report.converged False.
Raises ConvergenceError for a loop that does not converge (or a non-finite step).)doc")
      .def_static("mle", &mle, "manifold"_a, "x"_a, "weights"_a = py::none(), py::kw_only(),
                  "regularization"_a = py::none(), "tolerance"_a = 1e-10, "max_iterations"_a = 100,
                  "raise_if_not_converged"_a = true, "initial"_a = py::none(),
                  R"doc(The weighted maximum likelihood estimate, eq. (7) (Table II row 1), by Gauss-Newton.

Delta = sum_i h_i Log_mu(x_i) / sum_i h_i, mu <- Exp_mu(Delta) until |Delta| < tolerance; then
Sigma = sum_i h_i Log_mu(x_i) Log_mu(x_i)^T / sum_i h_i, regularised (riemlab.Regularization).
weights: (N,), finite and >= 0, default uniform. initial: where the loop starts (default the first
point with positive weight). Returns a Gaussian with .report. Raises DataError (no points, bad
weights), CovarianceError (singular estimate: use a regularization), ConvergenceError.)doc")
      .def("__repr__", &gaussian_repr);

  py::class_<PyGaussians>(m, "Gaussians",
                          "A sequence of Gaussians on one manifold: conditionals at many inputs, "
                          "GMR predictions, a TP-GMM reproduction. Index it for one riemlab.Gaussian "
                          "(with its report); .means and .covariances hold them all as arrays.")
      .def("__len__", [](const PyGaussians& b) { return b.gaussians.size(); })
      .def("__getitem__", &item, "i"_a)
      .def_property_readonly("manifold", [](const PyGaussians& b) { return manifold_object(*b.manifold); })
      .def_property_readonly("means", &means_of, "(N, ambient_dim)")
      .def_property_readonly("covariances", &covariances_of, "(N, dim, dim)")
      .def_readonly("reports", &PyGaussians::reports, "One ConvergenceReport per Gaussian.")
      .def_property_readonly(
          "iterations",
          [](const PyGaussians& b) {
            return report_field<std::int64_t>(b, [](const ConvergenceReport& r) { return r.iterations; });
          },
          "(N,) Gauss-Newton iterations.")
      .def_property_readonly(
          "converged",
          [](const PyGaussians& b) {
            return report_field<bool>(b, [](const ConvergenceReport& r) { return r.converged; });
          },
          "(N,) whether each loop converged.")
      .def_property_readonly(
          "final_steps",
          [](const PyGaussians& b) {
            return report_field<double>(b, [](const ConvergenceReport& r) { return r.final_step; });
          },
          "(N,) |Delta| of each loop's last step.")
      .def_property_readonly(
          "responsibilities",
          [](const PyGaussians& b) -> py::object {
            if (b.responsibilities.empty()) return py::none();
            const std::size_t k = b.responsibilities.front().size();
            py::array_t<double> out({static_cast<py::ssize_t>(b.responsibilities.size()),
                                     static_cast<py::ssize_t>(k)});
            double* o = out.mutable_data();
            for (std::size_t i = 0; i < b.responsibilities.size(); ++i)
              std::copy(b.responsibilities[i].begin(), b.responsibilities[i].end(), o + i * k);
            return out;
          },
          "For GMR predictions: (N, K) responsibilities h_i (eq. 21); else None.")
      .def("__repr__", [](const PyGaussians& b) {
        return "riemlab.Gaussians(" + std::to_string(b.gaussians.size()) + " on " +
               b.manifold->key() + ")";
      });

  m.def("product", &product, "gaussians"_a, py::kw_only(), "parallel_transport"_a = true,
        "tolerance"_a = 1e-10, "max_iterations"_a = 100, "raise_if_not_converged"_a = true,
        "initial"_a = py::none(),
        R"doc(The product of P Gaussians as one Gaussian, eqs. (12)-(15) (Table II row 2): all P jointly.

Gauss-Newton on mu~: Delta = (sum_p Lambda||_p)^-1 sum_p Lambda||_p Log_mu~(mu_p) with
Lambda||_p = R_p Sigma_p^-1 R_p^T, R_p the transport mu_p -> mu~ recomputed at every iteration;
Sigma~ = (sum_p Lambda||_p)^-1. parallel_transport=False uses R_p = I (comparison only). Starts at
the first mean unless initial is given. Returns a Gaussian with .report.)doc");
  m.def("product_log_likelihood", &product_log_likelihood, "gaussians"_a, "x"_a,
        "The true log-likelihood of the product, eq. (12): sum_p log N(x; mu_p, Sigma_p) at every "
        "row of x.");
}

}  // namespace riemlab::python
