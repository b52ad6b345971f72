// The engine's exceptions as Python exceptions, with the same messages:
//   riemlab.Error (Exception)                  riemlab::Error, the base of all below
//     DomainError (Error, ValueError)          a point off the manifold, a Log at the cut locus
//     CovarianceError (Error, ValueError)      a covariance not symmetric positive definite
//     DimensionError (Error, ValueError)       sizes or shapes that do not match
//     DataError (Error, ValueError)            data an estimate cannot be computed from
//     ConvergenceError (Error, RuntimeError)   a Gauss-Newton loop that did not converge
//     JsonError (Error, ValueError)            a scene or configuration value of the wrong type
//       ParseError (JsonError)                 malformed JSON text
//     SceneError (Error, ValueError)           a scene that cannot be drawn
//     IoError (Error, OSError)                 a file that cannot be read
// A plain riemlab::Error (an option out of range, such as a tolerance <= 0) is riemlab.Error.
#pragma once

#include <pybind11/pybind11.h>

namespace riemlab::python {

void register_errors(pybind11::module_& m);

}  // namespace riemlab::python
