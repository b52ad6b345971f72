// Helpers shared by the binding files (py_objects.hpp).
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {

std::string factor_list(const ManifoldApi& m) {
  const std::vector<const ManifoldApi*> f = m.factors();
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i)
    out += (i ? ", " : "") + std::to_string(i) + " (" + f[i]->key() + ")";
  return out;
}

unsigned read_factors(py::handle value, const ManifoldApi& m, const char* name,
                      std::vector<int>* indices) {
  const std::size_t count = m.factors().size();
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
  unsigned mask = 0;
  for (const py::object& item : items) {
    const auto i = static_cast<int>(read_integer(item, name, 0, 1000));
    if (i >= static_cast<int>(count))
      throw DimensionError(std::string(name) + ": " + m.key() + " has no factor " +
                           std::to_string(i) + " (its factors: " + factor_list(m) + ")");
    if (mask & (1u << i))
      throw DimensionError(std::string(name) + ": factor " + std::to_string(i) +
                           " is listed twice");
    if (mask >> i)
      throw DimensionError(std::string(name) + ": list the factors in increasing order (factor " +
                           std::to_string(i) + " comes after a higher one)");
    mask |= 1u << i;
    if (indices) indices->push_back(i);
  }
  if (mask == 0) throw DimensionError(std::string(name) + ": no factors given");
  return mask;
}

namespace {

std::string sub_key(const ManifoldApi& m, unsigned mask) {
  const std::vector<const ManifoldApi*> f = m.factors();
  std::string key;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (mask & (1u << i)) key += (key.empty() ? "" : "x") + f[i]->key();
  return key;
}

std::string mask_text(unsigned mask) {
  std::string out = "[";
  for (unsigned i = 0; (mask >> i) != 0; ++i)
    if (mask & (1u << i)) out += (out.size() > 1 ? ", " : "") + std::to_string(i);
  return out + "]";
}

}  // namespace

const ManifoldApi& sub_manifold(const ManifoldApi& m, unsigned mask) {
  const std::string key = sub_key(m, mask);
  const ManifoldApi* sub = find_manifold(key);
  if (!sub)
    throw DimensionError("the factors " + mask_text(mask) + " of " + m.key() + " make " + key +
                         ", which is not one of riemlab's manifolds (riemlab.manifolds())");
  return *sub;
}

std::string supported_splits(const ManifoldApi& m) {
  const unsigned all = (1u << m.factors().size()) - 1;
  std::string out;
  for (unsigned mask = 1; mask < all; ++mask)
    if (find_manifold(sub_key(m, mask)) && find_manifold(sub_key(m, all & ~mask)))
      out += (out.empty() ? "" : ", ") + mask_text(mask);
  return out.empty() ? "none" : out;
}

Split split_of(const ManifoldApi& m, unsigned mask, const char* operation) {
  const unsigned all = (1u << m.factors().size()) - 1;
  if (mask == all)
    throw DimensionError(std::string(operation) + ": inputs: every factor of " + m.key() +
                         " is an input; at least one must remain as the output");
  const ManifoldApi* in = find_manifold(sub_key(m, mask));
  const ManifoldApi* out = find_manifold(sub_key(m, all & ~mask));
  if (!in || !out)
    throw DimensionError(std::string(operation) + ": the inputs " + mask_text(mask) + " of " +
                         m.key() + " split it into " + sub_key(m, mask) + " and " +
                         sub_key(m, all & ~mask) + ", and " + (in ? sub_key(m, all & ~mask) : sub_key(m, mask)) +
                         " is not one of riemlab's manifolds; the inputs it supports on " + m.key() +
                         ": " + supported_splits(m));
  return {in, out};
}

std::string points_of(const ManifoldApi& m) { return "points of " + m.key(); }
std::string tangents_of(const ManifoldApi& m) { return "tangent vectors of " + m.key(); }

GaussNewtonOptions gauss_newton(double tolerance, int max_iterations, bool raise) {
  return GaussNewtonOptions{tolerance, max_iterations, raise};
}

std::vector<const GaussianBase*> read_gaussians(py::handle value, const char* name,
                                                std::vector<GaussianPtr>& keep) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
    throw py::type_error(std::string(name) + ": expected a list of riemlab.Gaussian, got " +
                         py::repr(value).cast<std::string>());
  std::vector<const GaussianBase*> out;
  std::size_t i = 0;
  for (py::handle item : py::reinterpret_borrow<py::sequence>(value)) {
    if (!py::isinstance<PyGaussian>(item))
      throw py::type_error(std::string(name) + "[" + std::to_string(i) +
                           "]: expected a riemlab.Gaussian, got " + py::repr(item).cast<std::string>());
    keep.push_back(item.cast<const PyGaussian&>().gaussian);
    out.push_back(keep.back().get());
    if (&out.back()->manifold() != &out.front()->manifold())
      throw DimensionError(std::string(name) + "[" + std::to_string(i) + "]: a Gaussian on " +
                           out.back()->manifold().key() + " among Gaussians on " +
                           out.front()->manifold().key());
    ++i;
  }
  return out;
}

PyGaussians to_batch(const ManifoldApi& m, std::vector<Estimated>&& estimates) {
  PyGaussians out;
  out.manifold = &m;
  out.gaussians.reserve(estimates.size());
  out.reports.reserve(estimates.size());
  for (Estimated& e : estimates) {
    out.gaussians.push_back(std::move(e.gaussian));
    out.reports.push_back(std::move(e.report));
  }
  return out;
}

PyGaussians to_batch(const ManifoldApi& m, std::vector<GmrAnswer>&& answers) {
  PyGaussians out;
  out.manifold = &m;
  out.gaussians.reserve(answers.size());
  out.reports.reserve(answers.size());
  out.responsibilities.reserve(answers.size());
  for (GmrAnswer& a : answers) {
    out.gaussians.push_back(std::move(a.gaussian));
    out.reports.push_back(std::move(a.report));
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
