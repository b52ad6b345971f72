// riemlab.track: tracking a reference distribution on any product by a batch LQR in tangent
// space, or by receding horizon (engine/control/tracking.hpp, docs/control.md); riemlab.Tracking,
// what it returns.
#include <pybind11/stl.h>

#include <string>

#include "engine/control/tracking.hpp"
#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

// The reference N(mu_t, Sigma_t), t = 0..T-1: means (T, width), covariances (T, dim, dim).
TrackingReference read_reference(const Manifold& m, py::handle means, py::handle covariances) {
  const RowsArg mu = read_rows(means, "means", m.ambient_dim(), points_of(m));
  const RowsArg sigma = read_matrices(covariances, "covariances", m.dim(),
                                      "covariances in the tangent space at each mean");
  if (mu.n != sigma.n)
    throw DimensionError("track: " + std::to_string(mu.n) + " means but " +
                         std::to_string(sigma.n) + " covariances (one per step)");
  TrackingReference reference;
  reference.means.reserve(mu.n);
  reference.covariances.reserve(mu.n);
  const auto mean_columns = mu.columns();
  const auto matrix_rows = sigma.columns();
  for (std::size_t t = 0; t < mu.n; ++t) {
    const auto i = static_cast<Eigen::Index>(t);
    reference.means.emplace_back(mean_columns.col(i));
    // Row-major (d, d) numbers; a covariance is symmetric, but transpose anyway to be exact.
    reference.covariances.emplace_back(
        Eigen::Map<const Eigen::MatrixXd>(matrix_rows.col(i).data(), m.dim(), m.dim()).transpose());
  }
  return reference;
}

py::dict tracking_options_echo(const TrackingOptions& o, int horizon) {
  return py::dict("dt"_a = o.dt, "control_cost"_a = o.control_cost,
                  "transport_precisions"_a = o.transport_precisions, "horizon"_a = horizon);
}

struct PyTracking {
  Manifold manifold;
  TrackingResult result;
  py::dict options;
};

PyTracking track_of(const PyManifold& manifold, py::handle start, py::handle means,
                    py::handle covariances, double dt, double control_cost, py::handle horizon,
                    bool transport_precisions, double tolerance, int max_iterations, bool raise) {
  const Manifold& m = manifold.manifold;
  const RowsArg x0 = read_row(start, "start", m.ambient_dim(), a_point_of(m));
  const TrackingReference reference = read_reference(m, means, covariances);
  TrackingOptions options;
  options.dt = dt;
  options.control_cost = control_cost;
  options.transport_precisions = transport_precisions;
  options.gauss_newton = gauss_newton(tolerance, max_iterations, raise);
  const int steps = static_cast<int>(reference.means.size());
  const int receding =
      horizon.is_none() ? 0 : static_cast<int>(read_integer(horizon, "horizon", 2, steps));
  PyTracking out{m, {}, tracking_options_echo(options, receding)};
  py::gil_scoped_release release;
  out.result = receding ? track_receding(m, x0.vector(), reference, receding, options)
                        : track(m, x0.vector(), reference, options);
  return out;
}

// A dim x n (or ambient x n) engine matrix as numpy's (n, rows).
py::array_t<double> rows_of(const Eigen::MatrixXd& columns) {
  const Eigen::MatrixXd rows = columns.transpose();
  py::array_t<double> a({rows.rows(), rows.cols()});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      a.mutable_data(), rows.rows(), rows.cols()) = rows;
  return a;
}

constexpr const char* kTrackDoc =
    R"doc(Track a reference distribution from a start point: a batch LQR on the manifold (docs/control.md).

track(manifold, start, means, covariances, *, dt=0.01, control_cost=1e-3, horizon=None,
      transport_precisions=True, tolerance=1e-10, max_iterations=50, raise_if_not_converged=True)

A double integrator in tangent space (state: point and velocity; control: an acceleration), cost
sum_t Log_x_t(mu_t)' Sigma_t^-1 Log_x_t(mu_t) + control_cost |u_t|^2, re-linearised around its own
trajectory until the step falls below tolerance. means (T, width) and covariances (T, dim, dim), as
GMR's .means and .covariances; the trajectory starts at `start` at rest. horizon=None solves the
whole horizon at once; an integer H applies one command per step of the LQR over the next H steps
(receding horizon). transport_precisions=False uses Sigma_t^-1 without moving it from mu_t to x_t
(for comparison). Returns a riemlab.Tracking.)doc";

}  // namespace

void bind_tracking(py::module_& m) {
  py::class_<PyTracking>(m, "Tracking",
                         "The result of riemlab.track: the trajectory, its controls, cost, report.")
      .def_property_readonly("manifold", [](const PyTracking& t) { return PyManifold{t.manifold}; })
      .def_property_readonly("states", [](const PyTracking& t) { return rows_of(t.result.states); },
                             "(T, width): the points x_0 (the start) ... x_{T-1}")
      .def_property_readonly(
          "velocities", [](const PyTracking& t) { return rows_of(t.result.velocities); },
          "(T, dim): v_t in the tangent basis at x_t (eq. 5)")
      .def_property_readonly("controls",
                             [](const PyTracking& t) { return rows_of(t.result.controls); },
                             "(T - 1, dim): the accelerations u_t at x_t")
      .def_property_readonly("cost", [](const PyTracking& t) { return t.result.cost; },
                             "The cost of the returned trajectory.")
      .def_property_readonly(
          "report", [](const PyTracking& t) { return t.result.report; },
          "The re-linearisation loop's ConvergenceReport (receding horizon: one step per tick).")
      .def_readonly("options", &PyTracking::options, "dt, control_cost, transport_precisions, horizon")
      .def("__repr__", [](const PyTracking& t) {
        return "riemlab.Tracking(" + t.manifold.name() + ", " +
               std::to_string(t.result.states.cols()) + " steps, cost " + format(t.result.cost) +
               ", " + t.result.report.to_string() + ")";
      });
  m.def("track", &track_of, "manifold"_a, "start"_a, "means"_a, "covariances"_a, py::kw_only(),
        "dt"_a = 0.01, "control_cost"_a = 1e-3, "horizon"_a = py::none(),
        "transport_precisions"_a = true, "tolerance"_a = 1e-10, "max_iterations"_a = 50,
        "raise_if_not_converged"_a = true, kTrackDoc);
}

}  // namespace riemlab::python
