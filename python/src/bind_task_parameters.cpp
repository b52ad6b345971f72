// riemlab.TaskParameters: a frame (A, b) on any manifold moving points, Gaussians and GMMs
// between local and global coordinates (eqs. 26-27; engine/mixture/task_parameters.hpp).
#include <pybind11/stl.h>

#include <memory>

#include "engine/mixture/task_parameters.hpp"
#include "python/src/py_objects.hpp"
#include "python/src/row_errors.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

using Frame = TaskParameters<Manifold>;

PyTaskParameters make_frame(const PyManifold& manifold, py::handle a, py::handle b) {
  const Manifold& m = manifold.manifold;
  const RowsArg matrix = read_matrix(a, "A", m.dim(), "a linear map of the tangent space at e");
  const RowsArg origin = read_row(b, "b", m.ambient_dim(), "the frame's origin, " + a_point_of(m));
  return {std::make_shared<const Frame>(m, matrix.matrix(), origin.vector())};
}

PyTaskParameters frame_translation(const PyManifold& manifold, py::handle b) {
  const Manifold& m = manifold.manifold;
  const RowsArg origin = read_row(b, "b", m.ambient_dim(), a_point_of(m));
  return {std::make_shared<const Frame>(Frame::translation(m, origin.vector()))};
}

// Every row of x through f (to_global or to_local of a point), its errors naming the row.
template <class F>
py::array_t<double> frame_move_points(const Frame& t, py::handle x, const char* operation, F&& f) {
  const Manifold& m = t.manifold();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  py::array_t<double> out = new_rows(points.n, m.ambient_dim(), points.single, "the result");
  auto y = columns_of(out, m.ambient_dim(), points.n);
  py::gil_scoped_release release;
  const auto p = points.columns();
  for (Eigen::Index i = 0; i < p.cols(); ++i)
    y.col(i) =
        indexed(operation, "point", static_cast<std::size_t>(i), [&] { return f(p.col(i)); });
  return out;
}

py::object frame_to_global(const PyTaskParameters& self, py::handle x) {
  const Frame& t = *self.parameters;
  if (py::isinstance<PyGaussian>(x))
    return py::cast(gaussian_object(t.to_global(*x.cast<const PyGaussian&>().gaussian)));
  if (py::isinstance<PyGmm>(x))
    return py::cast(
        PyGmm{std::make_shared<const Gmm<Manifold>>(t.to_global(*x.cast<const PyGmm&>().gmm)),
              std::nullopt});
  return frame_move_points(t, x, "to_global", [&](const auto& p) { return t.to_global(p); });
}

py::array_t<double> frame_to_local(const PyTaskParameters& self, py::handle x) {
  const Frame& t = *self.parameters;
  return frame_move_points(t, x, "to_local", [&](const auto& p) { return t.to_local(p); });
}

constexpr const char* kFrameDoc = R"doc(Task parameters (A, b) of a frame of reference (eqs. 26-27).

A (dim, dim) acts on the tangent space at the origin e (a rotation, for a frame), b is the frame's
origin. A point or Gaussian given in the frame moves to the global frame by
mu_A,b = Exp_b(A Log_e(mu)) (26), Sigma_A,b = R (A Sigma A^T) R^T with R the transport
b -> mu_A,b (27). Raises DomainError for b off the manifold, DataError for a non-invertible A.)doc";

}  // namespace

void bind_task_parameters(py::module_& m) {
  py::class_<PyTaskParameters>(m, "TaskParameters", kFrameDoc)
      .def(py::init(&make_frame), "manifold"_a, "A"_a, "b"_a)
      .def_static("translation", &frame_translation, "manifold"_a, "b"_a, "The frame at b with A = I.")
      .def_property_readonly(
          "manifold",
          [](const PyTaskParameters& t) { return PyManifold{t.parameters->manifold()}; })
      .def_property_readonly(
          "A", [](const PyTaskParameters& t) { return matrix_array(t.parameters->a()); })
      .def_property_readonly(
          "b", [](const PyTaskParameters& t) { return vector_array(t.parameters->b(), "b"); })
      .def("to_global", &frame_to_global, "x"_a,
           "Local -> global: points (eq. 26), a Gaussian (26-27) or a GMM (every component; priors "
           "unchanged).")
      .def("to_local", &frame_to_local, "x"_a,
           "Global -> local for points: Exp_e(A^-1 Log_b(x)), the inverse of eq. (26).");
}

}  // namespace riemlab::python
