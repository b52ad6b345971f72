// riemlab.Gmr: Gaussian mixture regression (eqs. 19-25) of a GMM on any product, on any split of
// its factors into inputs and outputs (engine/mixture/gmr.hpp, Gmr<Manifold>); and GMM.gmr.
#include <pybind11/stl.h>

#include <memory>
#include <vector>

#include "engine/mixture/gmr.hpp"
#include "python/src/py_objects.hpp"
#include "python/src/row_errors.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

PyGmr make_gmr(const PyGmm& gmm, py::handle inputs, double marginal_below, bool parallel_transport,
               double tolerance, int max_iterations, bool raise) {
  std::vector<int> factors = read_inputs(inputs, gmm.gmm->manifold(), "GMR");
  const GaussNewtonOptions gn = gauss_newton(tolerance, max_iterations, raise);
  const GmrOptions options{ConditionOptions{gn, parallel_transport}, gn, marginal_below};
  return {std::make_shared<const Gmr<Manifold>>(*gmm.gmm, factors, options), std::move(factors)};
}

// Gmr::predict at every row, reusing one workspace (as Gmr::batch), each answer made a Gaussian
// as Gmr::operator() makes it.
py::object gmr_predict(const PyGmr& self, py::handle values) {
  const Gmr<Manifold>& gmr = *self.gmr;
  const Manifold& in = gmr.input();
  const RowsArg x = read_rows(values, "values", in.ambient_dim(), points_of(in) + " (the inputs)");
  std::vector<GmrResult<Manifold>> answers;
  {
    py::gil_scoped_release release;
    const auto columns = x.columns();
    answers.reserve(x.n);
    Gmr<Manifold>::Prediction out;
    Gmr<Manifold>::Workspace work;
    for (Eigen::Index i = 0; i < columns.cols(); ++i) {
      indexed("GMR", "input", static_cast<std::size_t>(i),
              [&] { gmr.predict(columns.col(i), out, work); });
      answers.push_back({Gaussian<Manifold>(gmr.output(), out.mean, out.covariance),
                         out.responsibilities, out.report});
    }
  }
  return single_or_batch(to_batch(gmr.output(), std::move(answers)), x.single);
}

constexpr const char* kGmrDoc =
    R"doc(Gaussian mixture regression (eqs. 19-25): P(x_O | x_I) of a GMM on a product as one Gaussian.

Gmr(gmm, inputs): inputs the input factors (an index or an increasing list, e.g. [0, 2]); the
others are the output. h_i is proportional to pi_i N(x_I; mu_i,I, Sigma_i,II) (eq. 21 with the
priors); mu_O the iterated weighted mean of the components' conditional means (16-18, 22-23);
Sigma_O = sum_i h_i R_i Sigma_i,O|I R_i^T (24-25). marginal_below: components with h_i below it
contribute their output marginal (default 1e-12: exact to the tolerance, and far components are not
conditioned; the reference library uses 1e-5; 0 conditions every component).)doc";

constexpr const char* kPredictDoc =
    R"doc(N(mu_O, Sigma_O) at every input: values are points of the input factors, (N, width) or one row.

Returns riemlab.Gaussians (means (N, ambient), covariances, responsibilities (N, K), reports of
the mean loop), or one Gaussian for one row.)doc";

}  // namespace

void add_regression(py::class_<PyGmm>& cls) {
  cls.def("gmr", &make_gmr, "inputs"_a, py::kw_only(), "marginal_below"_a = GmrOptions{}.marginal_below,
          "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
          "raise_if_not_converged"_a = true, "riemlab.Gmr(self, inputs, ...).");
}

void bind_gmr(py::module_& m) {
  py::class_<PyGmr>(m, "Gmr", kGmrDoc)
      .def(py::init(&make_gmr), "gmm"_a, "inputs"_a, py::kw_only(), "marginal_below"_a = GmrOptions{}.marginal_below,
           "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
           "raise_if_not_converged"_a = true)
      .def_property_readonly("input", [](const PyGmr& g) { return PyManifold{g.gmr->input()}; })
      .def_property_readonly("output", [](const PyGmr& g) { return PyManifold{g.gmr->output()}; })
      .def_readonly("inputs", &PyGmr::inputs)
      .def("predict", &gmr_predict, "values"_a, kPredictDoc);
}

}  // namespace riemlab::python
