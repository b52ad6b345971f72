// riemlab.Gaussian.condition and .marginal on any split of any product (Table II row 3, eqs.
// 16-18; engine/gaussian/condition.hpp): the engine's Conditioner<Manifold>, prepared once for
// all the inputs of a call.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/gaussian/condition.hpp"
#include "python/src/py_objects.hpp"
#include "python/src/row_errors.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

py::object condition_of(const PyGaussian& self, py::handle inputs, py::handle values,
                     bool parallel_transport, double tolerance, int max_iterations, bool raise) {
  const Gaussian<Manifold>& joint = *self.gaussian;
  const std::vector<int> factors = read_inputs(inputs, joint.manifold(), "condition");
  const ConditionOptions options{gauss_newton(tolerance, max_iterations, raise),
                                 parallel_transport};
  const Conditioner<Manifold> conditioner(joint, factors, options);
  const Manifold& in = conditioner.input();
  const RowsArg x = read_rows(values, "values", in.ambient_dim(), points_of(in) + " (the inputs)");
  std::vector<Estimate<Manifold>> estimates;
  {
    py::gil_scoped_release release;
    const auto columns = x.columns();
    estimates.reserve(x.n);
    // Conditioner::operator() at every input, its buffers reused from one input to the next.
    Conditioner<Manifold>::Workspace work;
    Conditional out;
    for (Eigen::Index i = 0; i < columns.cols(); ++i) {
      indexed("condition", "input", static_cast<std::size_t>(i),
              [&] { conditioner.condition(columns.col(i), nullptr, work, out); });
      estimates.push_back({Gaussian<Manifold>(conditioner.output(), out.mean, out.covariance),
                           out.report});
    }
  }
  return single_or_batch(to_batch(conditioner.output(), std::move(estimates)), x.single);
}

// All the factors in order: the Gaussian itself; else the engine's marginal on the sub-product.
PyGaussian marginal_of(const PyGaussian& g, py::handle factors) {
  const Manifold& m = g.gaussian->manifold();
  const std::vector<int> keep = read_factors(factors, m, "factors");
  if (static_cast<int>(keep.size()) == m.factor_count())
    return {g.gaussian, std::nullopt, std::nullopt};
  return gaussian_object(riemlab::marginal(*g.gaussian, keep));
}

constexpr const char* kConditionDoc =
    R"doc(The conditional N(x_O | x_I) on a product, eqs. (16)-(18) (Table II row 3), by Gauss-Newton.

inputs: the input factors (an index or an increasing list, e.g. [0, 2]); the others are the
output. values: points of the input factors' sub-product, (N, width) or one row. Returns a
Gaussian on the output factors (with .report) for one row, else a riemlab.Gaussians of N.
parallel_transport=False uses Lambda in place of Lambda|| (previous work, Fig. 9); it can fail to
converge: raise_if_not_converged=False then returns the last iterate with report.converged False.
Raises ConvergenceError for a loop that does not converge (or a non-finite step).)doc";

}  // namespace

void add_conditioning(py::class_<PyGaussian>& cls) {
  cls.def("condition", &condition_of, "inputs"_a, "values"_a, py::kw_only(),
          "parallel_transport"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 100,
          "raise_if_not_converged"_a = true, kConditionDoc)
      .def("marginal", &marginal_of, "factors"_a,
           "The marginal of some factors of a product (an index or an increasing list of them): "
           "their mean parts and covariance block, a Gaussian on the sub-product.");
}

}  // namespace riemlab::python
