// Helpers shared by the binding files (py_objects.hpp).
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {

std::string factor_list(const Manifold& m) {
  std::string out;
  for (int i = 0; i < m.factor_count(); ++i)
    out += (i ? ", " : "") + std::to_string(i) + " (" + m.factor(i).name() + ")";
  return out;
}

namespace {

// The items of an index or a sequence of them (a str is not one).
std::vector<py::object> index_items(py::handle value, const Manifold& m, const char* name) {
  std::vector<py::object> items;
  if (PyIndex_Check(value.ptr()) && !PyBool_Check(value.ptr())) {
    items.push_back(py::reinterpret_borrow<py::object>(value));
  } else if (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value)) {
    for (py::handle item : py::reinterpret_borrow<py::sequence>(value))
      items.push_back(py::reinterpret_borrow<py::object>(item));
  } else {
    throw py::type_error(std::string(name) + ": expected a factor index or a list of them (the "
                         "factors of " + m.key() + ": " + factor_list(m) + "), got " +
                         py::repr(value).cast<std::string>());
  }
  return items;
}

}  // namespace

std::vector<int> read_factors(py::handle value, const Manifold& m, const char* name) {
  const std::vector<py::object> items = index_items(value, m, name);
  std::vector<int> out;
  std::vector<bool> seen(static_cast<std::size_t>(m.factor_count()), false);
  for (const py::object& item : items) {
    const auto i = static_cast<int>(read_integer(item, name, 0, std::numeric_limits<int>::max()));
    if (i >= m.factor_count())
      throw DimensionError(std::string(name) + ": " + m.key() + " has no factor " +
                           std::to_string(i) + " (its factors: " + factor_list(m) + ")");
    if (seen[i])
      throw DimensionError(std::string(name) + ": factor " + std::to_string(i) +
                           " is listed twice");
    if (!out.empty() && i < out.back())
      throw DimensionError(std::string(name) + ": list the factors in increasing order (factor " +
                           std::to_string(i) + " comes after a higher one)");
    seen[i] = true;
    out.push_back(i);
  }
  if (out.empty()) throw DimensionError(std::string(name) + ": no factors given");
  return out;
}

std::vector<int> read_inputs(py::handle value, const Manifold& m, const char* operation) {
  std::vector<int> inputs = read_factors(value, m, "inputs");
  if (static_cast<int>(inputs.size()) == m.factor_count())
    throw DimensionError(std::string(operation) + ": inputs: every factor of " + m.key() +
                         " is an input; at least one must remain as the output");
  return inputs;
}

std::string points_of(const Manifold& m) {
  return "points of " + m.key();
}
std::string tangents_of(const Manifold& m) {
  return "tangent vectors of " + m.key();
}
std::string a_point_of(const Manifold& m) {
  return "a point of " + m.key();
}

GaussNewtonOptions gauss_newton(double tolerance, int max_iterations, bool raise) {
  return GaussNewtonOptions{tolerance, max_iterations, raise};
}

Regularization read_regularization(py::handle value, const char* name) {
  if (value.is_none()) return Regularization::none();
  if (!py::isinstance<Regularization>(value))
    throw py::type_error(std::string(name) + ": expected a riemlab.Regularization or None, got " +
                         py::repr(value).cast<std::string>());
  return value.cast<Regularization>();
}

int read_threads(py::handle threads) {
  return static_cast<int>(read_integer(threads, "threads", 0, 256));
}

std::vector<const Gaussian<Manifold>*> read_gaussians(py::handle value, const char* name,
                                                      std::vector<GaussianPtr>& keep) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
    throw py::type_error(std::string(name) + ": expected a list of riemlab.Gaussian, got " +
                         py::repr(value).cast<std::string>());
  std::vector<const Gaussian<Manifold>*> out;
  for (py::handle item : py::reinterpret_borrow<py::sequence>(value)) {
    const std::string at = std::string(name) + "[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<PyGaussian>(item))
      throw py::type_error(at + ": expected a riemlab.Gaussian, got " +
                           py::repr(item).cast<std::string>());
    keep.push_back(item.cast<const PyGaussian&>().gaussian);
    out.push_back(keep.back().get());
    if (!(out.back()->manifold() == out.front()->manifold()))
      throw DimensionError(at + ": a Gaussian on " + out.back()->manifold().key() +
                           " among Gaussians on " + out.front()->manifold().key());
  }
  return out;
}

PyGaussian gaussian_object(Gaussian<Manifold>&& g) {
  return {std::make_shared<const Gaussian<Manifold>>(std::move(g)), std::nullopt, std::nullopt};
}

PyGaussian gaussian_object(Estimate<Manifold>&& e) {
  PyGaussian out = gaussian_object(std::move(e.gaussian));
  out.report = std::move(e.report);
  return out;
}

PyGaussians to_batch(const Manifold& m, std::vector<Estimate<Manifold>>&& estimates) {
  PyGaussians out{m, {}, {}, {}};
  out.gaussians.reserve(estimates.size());
  out.reports.reserve(estimates.size());
  for (Estimate<Manifold>& e : estimates) {
    out.gaussians.push_back(std::make_shared<const Gaussian<Manifold>>(std::move(e.gaussian)));
    out.reports.push_back(std::move(e.report));
  }
  return out;
}

PyGaussians to_batch(const Manifold& m, std::vector<GmrResult<Manifold>>&& answers) {
  PyGaussians out{m, {}, {}, {}};
  out.gaussians.reserve(answers.size());
  out.reports.reserve(answers.size());
  out.responsibilities.reserve(answers.size());
  for (GmrResult<Manifold>& a : answers) {
    out.gaussians.push_back(std::make_shared<const Gaussian<Manifold>>(std::move(a.gaussian)));
    out.reports.push_back(std::move(a.mean_report));
    out.responsibilities.push_back(std::move(a.responsibilities));
  }
  return out;
}

py::object single_or_batch(PyGaussians&& batch, bool single) {
  if (single && batch.gaussians.size() == 1) {
    PyGaussian g{batch.gaussians[0], std::nullopt, std::nullopt};
    if (!batch.reports.empty()) g.report = batch.reports[0];
    if (!batch.responsibilities.empty()) g.responsibilities = batch.responsibilities[0];
    return py::cast(std::move(g));
  }
  return py::cast(std::move(batch));
}

}  // namespace riemlab::python
