// riemlab.ConvergenceReport (a Gauss-Newton loop, eqs. 8-11), riemlab.EmReport (an EM run,
// Sec. III-C) and riemlab.Regularization (how a covariance estimate is kept SPD).
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

const char* stop_name(EmStop s) {
  switch (s) {
    case EmStop::Converged:
      return "converged";
    case EmStop::StepCap:
      return "step_cap";
    case EmStop::LikelihoodDecreased:
      return "likelihood_decreased";
  }
  return "";
}

std::string regularization_repr(const Regularization& r) {
  switch (r.kind) {
    case Regularization::Kind::None:
      return "riemlab.Regularization.none()";
    case Regularization::Kind::Shrinkage:
      return "riemlab.Regularization.shrinkage(" + format(r.lambda) + ")";
    case Regularization::Kind::MinEigenvalue:
      return "riemlab.Regularization.min_eigenvalue(" + format(r.lambda) + ")";
  }
  return {};
}

void bind_convergence_report(py::module_& m) {
  py::class_<ConvergenceReport>(m, "ConvergenceReport",
                                "The report of a Gauss-Newton loop (eqs. 8-11): iterations, final "
                                "|Delta|, converged, and |Delta| of every step.")
      .def_readonly("iterations", &ConvergenceReport::iterations, "Gauss-Newton steps taken.")
      .def_readonly("final_step", &ConvergenceReport::final_step, "|Delta| of the last step.")
      .def_readonly("converged", &ConvergenceReport::converged,
                    "Whether |Delta| fell below the tolerance within the iteration cap.")
      .def_readonly("steps", &ConvergenceReport::steps, "|Delta| of every step, in order.")
      .def("__repr__",
           [](const ConvergenceReport& r) { return "ConvergenceReport(" + r.to_string() + ")"; });
}

void bind_em_report(py::module_& m) {
  py::class_<EmReport>(m, "EmReport",
                       "The report of an EM run: the average log-likelihood of every step (never "
                       "decreasing), the number of M steps, and why it stopped.")
      .def_property_readonly(
          "average_log_likelihood",
          [](const EmReport& r) {
            return py::array_t<double>(static_cast<py::ssize_t>(r.average_log_likelihood.size()),
                                       r.average_log_likelihood.data());
          },
          "L_0 (initial model) ... L of the returned model.")
      .def_readonly("steps", &EmReport::steps, "M steps in the returned model.")
      .def_property_readonly(
          "stop", [](const EmReport& r) { return stop_name(r.stop); },
          "'converged', 'step_cap' or 'likelihood_decreased'.")
      .def_property_readonly("converged", &EmReport::converged)
      .def_readonly("rejected_decrease", &EmReport::rejected_decrease,
                    "L_{s-1} - L_s of a rejected step (0 if none).")
      .def("__repr__", [](const EmReport& r) { return "EmReport(" + r.to_string() + ")"; });
}

Regularization regularization_shrinkage(double l) {
  if (!(l >= 0.0 && l <= 1.0))
    throw py::value_error("Regularization.shrinkage: expected l in [0, 1], got " + format(l));
  return Regularization::shrinkage(l);
}

Regularization regularization_min_eigenvalue(double l) {
  if (!(l >= 0.0 && std::isfinite(l)))
    throw py::value_error("Regularization.min_eigenvalue: expected a finite l >= 0, got " +
                          format(l));
  return Regularization::min_eigenvalue(l);
}

void bind_regularization(py::module_& m) {
  py::class_<Regularization>(m, "Regularization",
                             "How a covariance estimate is kept away from singular: none(), "
                             "shrinkage(l) = (1 - l) Sigma + l diag(Sigma), regularization_min_eigenvalue(l) = "
                             "Sigma + l I.")
      .def_static("none", &Regularization::none)
      .def_static("shrinkage", &regularization_shrinkage, "l"_a)
      .def_static("min_eigenvalue", &regularization_min_eigenvalue, "l"_a)
      .def_property_readonly("kind",
                             [](const Regularization& r) {
                               return r.kind == Regularization::Kind::None ? "none"
                                      : r.kind == Regularization::Kind::Shrinkage
                                          ? "shrinkage"
                                          : "min_eigenvalue";
                             })
      .def_readonly("amount", &Regularization::lambda, "lambda")
      .def("__repr__", &regularization_repr);
}

}  // namespace

void bind_reports(py::module_& m) {
  bind_convergence_report(m);
  bind_em_report(m);
  bind_regularization(m);
}

}  // namespace riemlab::python
