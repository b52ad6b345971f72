// The Gauss-Newton estimates of Table II rows 1-2 on any manifold: riemlab.Gaussian.mle (eq. 7)
// and riemlab.product / product_log_likelihood (eqs. 12-15), engine/gaussian/mle.hpp and
// product.hpp.
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/mle.hpp"
#include "engine/gaussian/product.hpp"
#include "python/src/py_objects.hpp"
#include "python/src/row_errors.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

PyGaussian mle_of(const PyManifold& manifold, py::handle x, py::handle weights,
               py::handle regularization, double tolerance, int max_iterations, bool raise,
               py::handle initial) {
  const Manifold& m = manifold.manifold;
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  std::optional<RowsArg> w;
  if (!weights.is_none())
    w = read_vector(weights, "weights", static_cast<std::ptrdiff_t>(points.n),
                    "one weight per point");
  MleOptions<Manifold> options{gauss_newton(tolerance, max_iterations, raise),
                               read_regularization(regularization, "regularization"), std::nullopt};
  if (!initial.is_none())
    options.initial = read_row(initial, "initial", m.ambient_dim(), a_point_of(m)).vector();
  py::gil_scoped_release release;
  return gaussian_object(
      riemlab::mle(m, points.columns(), w ? w->numbers() : std::span<const double>(), options));
}

PyGaussian product_of(py::handle gaussians, bool parallel_transport, double tolerance,
                   int max_iterations, bool raise, py::handle initial) {
  std::vector<GaussianPtr> keep;
  const std::vector<const Gaussian<Manifold>*> factors =
      read_gaussians(gaussians, "gaussians", keep);
  if (factors.empty()) throw DataError("product: no Gaussians to multiply");
  const Manifold& m = factors.front()->manifold();
  ProductOptions<Manifold> options{gauss_newton(tolerance, max_iterations, raise),
                                   parallel_transport, std::nullopt};
  if (!initial.is_none())
    options.initial = read_row(initial, "initial", m.ambient_dim(), a_point_of(m)).vector();
  py::gil_scoped_release release;
  return gaussian_object(riemlab::product(factors, options));
}

py::object product_log_likelihood_of(py::handle gaussians, py::handle x) {
  std::vector<GaussianPtr> keep;
  const std::vector<const Gaussian<Manifold>*> factors =
      read_gaussians(gaussians, "gaussians", keep);
  if (factors.empty()) throw DataError("product_log_likelihood: no Gaussians");
  const Manifold& m = factors.front()->manifold();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  py::array_t<double> out = new_vector(points.n);
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    const auto p = points.columns();
    for (Eigen::Index i = 0; i < p.cols(); ++i)
      o[i] = indexed("product_log_likelihood", "point", static_cast<std::size_t>(i),
                     [&] { return riemlab::product_log_likelihood(factors, p.col(i)); });
  }
  if (points.single) return py::float_(o[0]);
  return out;
}

constexpr const char* kMleDoc =
    R"doc(The weighted maximum likelihood estimate, eq. (7) (Table II row 1), by Gauss-Newton.

Delta = sum_i h_i Log_mu(x_i) / sum_i h_i, mu <- Exp_mu(Delta) until |Delta| < tolerance; then
Sigma = sum_i h_i Log_mu(x_i) Log_mu(x_i)^T / sum_i h_i, regularised (riemlab.Regularization).
weights: (N,), finite and >= 0, default uniform. initial: where the loop starts (default the first
point with positive weight). Returns a Gaussian with .report. Raises DataError (no points, bad
weights), CovarianceError (singular estimate: use a regularization), ConvergenceError.)doc";

constexpr const char* kProductDoc =
    R"doc(The product of P Gaussians as one Gaussian, eqs. (12)-(15) (Table II row 2): all P jointly.

Gauss-Newton on mu~: Delta = (sum_p Lambda||_p)^-1 sum_p Lambda||_p Log_mu~(mu_p) with
Lambda||_p = R_p Sigma_p^-1 R_p^T, R_p the transport mu_p -> mu~ recomputed at every iteration;
Sigma~ = (sum_p Lambda||_p)^-1. parallel_transport=False uses R_p = I (comparison only). Starts at
the first mean unless initial is given. Returns a Gaussian with .report.)doc";

}  // namespace

void add_estimates(py::class_<PyGaussian>& cls) {
  cls.def_static("mle", &mle_of, "manifold"_a, "x"_a, "weights"_a = py::none(), py::kw_only(),
                 "regularization"_a = py::none(), "tolerance"_a = 1e-10, "max_iterations"_a = 100,
                 "raise_if_not_converged"_a = true, "initial"_a = py::none(), kMleDoc);
}

void bind_products(py::module_& m) {
  m.def("product", &product_of, "gaussians"_a, py::kw_only(), "parallel_transport"_a = true,
        "tolerance"_a = 1e-10, "max_iterations"_a = 100, "raise_if_not_converged"_a = true,
        "initial"_a = py::none(), kProductDoc);
  m.def("product_log_likelihood", &product_log_likelihood_of, "gaussians"_a, "x"_a,
        "The true log-likelihood of the product, eq. (12): sum_p log N(x; mu_p, Sigma_p) at every "
        "row of x.");
}

}  // namespace riemlab::python
