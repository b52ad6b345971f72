// riemlab.Gaussians: many Gaussians on one manifold (conditionals at many inputs, GMR
// predictions, a TP-GMM reproduction) with their reports, as arrays.
#include <pybind11/stl.h>

#include <algorithm>
#include <string>

#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

PyGaussian batch_item(const PyGaussians& b, py::ssize_t i) {
  const auto n = static_cast<py::ssize_t>(b.gaussians.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n)
    throw py::index_error("index out of range for " + std::to_string(n) + " Gaussians");
  PyGaussian g{b.gaussians[i], std::nullopt, std::nullopt};
  if (!b.reports.empty()) g.report = b.reports[i];
  if (!b.responsibilities.empty()) g.responsibilities = b.responsibilities[i];
  return g;
}

py::array_t<double> batch_means(const PyGaussians& b) {
  const int a = b.manifold.ambient_dim();
  py::array_t<double> out = new_rows(b.gaussians.size(), a, false, "means");
  auto y = columns_of(out, a, b.gaussians.size());
  for (std::size_t i = 0; i < b.gaussians.size(); ++i)
    y.col(static_cast<Eigen::Index>(i)) = b.gaussians[i]->mean();
  return out;
}

py::array_t<double> batch_covariances(const PyGaussians& b) {
  const int d = b.manifold.dim();
  py::array_t<double> out = new_matrices(b.gaussians.size(), d, false);
  double* o = data_of(out);
  for (std::size_t i = 0; i < b.gaussians.size(); ++i)
    put_matrix(b.gaussians[i]->covariance(), o + i * d * d);
  return out;
}

template <class T, class F>
py::array_t<T> batch_report_field(const PyGaussians& b, F&& f) {
  py::array_t<T> out(static_cast<py::ssize_t>(b.reports.size()));
  T* o = out.mutable_data();
  for (std::size_t i = 0; i < b.reports.size(); ++i) o[i] = f(b.reports[i]);
  return out;
}

py::object batch_responsibilities(const PyGaussians& b) {
  if (b.responsibilities.empty()) return py::none();
  const std::size_t k = b.responsibilities.front().size();
  py::array_t<double> out(
      {static_cast<py::ssize_t>(b.responsibilities.size()), static_cast<py::ssize_t>(k)});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < b.responsibilities.size(); ++i)
    std::copy(b.responsibilities[i].begin(), b.responsibilities[i].end(), o + i * k);
  return out;
}

}  // namespace

void bind_gaussian_batch(py::module_& m) {
  py::class_<PyGaussians>(
      m, "Gaussians",
      "A sequence of Gaussians on one manifold: conditionals at many inputs, "
      "GMR predictions, a TP-GMM reproduction. Index it for one riemlab.Gaussian "
      "(with its report); .means and .covariances hold them all as arrays.")
      .def("__len__", [](const PyGaussians& b) { return b.gaussians.size(); })
      .def("__getitem__", &batch_item, "i"_a)
      .def_property_readonly("manifold",
                             [](const PyGaussians& b) { return PyManifold{b.manifold}; })
      .def_property_readonly("means", &batch_means, "(N, ambient_dim)")
      .def_property_readonly("covariances", &batch_covariances, "(N, dim, dim)")
      .def_readonly("reports", &PyGaussians::reports, "One ConvergenceReport per Gaussian.")
      .def_property_readonly(
          "iterations",
          [](const PyGaussians& b) {
            return batch_report_field<std::int64_t>(
                b, [](const ConvergenceReport& r) { return r.iterations; });
          },
          "(N,) Gauss-Newton iterations.")
      .def_property_readonly(
          "converged",
          [](const PyGaussians& b) {
            return batch_report_field<bool>(b, [](const ConvergenceReport& r) { return r.converged; });
          },
          "(N,) whether each loop converged.")
      .def_property_readonly(
          "final_steps",
          [](const PyGaussians& b) {
            return batch_report_field<double>(b, [](const ConvergenceReport& r) { return r.final_step; });
          },
          "(N,) |Delta| of each loop's last step.")
      .def_property_readonly(
          "responsibilities", &batch_responsibilities,
          "For GMR predictions: (N, K) responsibilities h_i (eq. 21); else None.")
      .def("__repr__", [](const PyGaussians& b) {
        return "riemlab.Gaussians(" + std::to_string(b.gaussians.size()) + " on " +
               b.manifold.key() + ")";
      });
}

}  // namespace riemlab::python
