#include "python/src/errors.hpp"

#include <exception>
#include <string>

#include "scenes/json_fields.hpp"
#include "engine/errors.hpp"
#include "engine/io/json.hpp"

namespace riemlab::python {
namespace {

namespace py = pybind11;

// The classes live as long as the process (the module keeps a reference too).
struct Classes {
  PyObject* error = nullptr;
  PyObject* domain = nullptr;
  PyObject* covariance = nullptr;
  PyObject* dimension = nullptr;
  PyObject* data = nullptr;
  PyObject* convergence = nullptr;
  PyObject* json = nullptr;
  PyObject* parse = nullptr;
  PyObject* scene = nullptr;
  PyObject* io = nullptr;
};
Classes classes;

PyObject* make_class(py::module_& m, const char* name, const char* doc, PyObject* base,
                     PyObject* builtin = nullptr) {
  const std::string full = std::string("riemlab.") + name;
  const py::tuple bases = builtin ? py::make_tuple(py::handle(base), py::handle(builtin))
                                  : py::make_tuple(py::handle(base));
  PyObject* cls = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr);
  if (cls == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(cls));
  return cls;
}

}  // namespace

void register_errors(py::module_& m) {
  Classes& c = classes;
  c.error = make_class(m, "Error", "Base of every error riemlab raises (riemlab::Error).",
                       PyExc_Exception);
  c.domain = make_class(m, "DomainError",
                        "A point that is not on the manifold, a non-finite tangent vector, or a "
                        "logarithm at the cut locus.", c.error, PyExc_ValueError);
  c.covariance = make_class(m, "CovarianceError",
                            "A covariance that is not symmetric positive definite.", c.error,
                            PyExc_ValueError);
  c.dimension = make_class(m, "DimensionError",
                           "Sizes or shapes that do not match (an array of the wrong shape, a "
                           "Gaussian on another manifold).", c.error, PyExc_ValueError);
  c.data = make_class(m, "DataError",
                      "Data an estimate cannot be computed from: no points, zero total weight, "
                      "negative weights, a component that lost its data.", c.error,
                      PyExc_ValueError);
  c.convergence = make_class(m, "ConvergenceError",
                             "A Gauss-Newton loop that reached its iteration cap, or produced a "
                             "non-finite step.", c.error, PyExc_RuntimeError);
  c.json = make_class(m, "JsonError",
                      "A scene or configuration value of the wrong type or length, or a missing "
                      "member (riemlab::json::TypeError).", c.error, PyExc_ValueError);
  c.parse = make_class(m, "ParseError", "Malformed JSON text (riemlab::json::ParseError).", c.json);
  c.scene = make_class(m, "SceneError", "A scene that cannot be drawn (scenes::SceneFileError).",
                       c.error, PyExc_ValueError);
  c.io = make_class(m, "IoError", "A file that cannot be read or written.", c.error,
                    PyExc_OSError);

  py::register_exception_translator([](std::exception_ptr p) {
    const Classes& k = classes;
    try {
      if (p) std::rethrow_exception(p);
    } catch (const json::ParseError& e) {
      PyErr_SetString(k.parse, e.what());
    } catch (const json::TypeError& e) {
      PyErr_SetString(k.json, e.what());
    } catch (const json::IoError& e) {
      PyErr_SetString(k.io, e.what());
    } catch (const DomainError& e) {
      PyErr_SetString(k.domain, e.what());
    } catch (const CovarianceError& e) {
      PyErr_SetString(k.covariance, e.what());
    } catch (const DimensionError& e) {
      PyErr_SetString(k.dimension, e.what());
    } catch (const DataError& e) {
      PyErr_SetString(k.data, e.what());
    } catch (const ConvergenceError& e) {
      PyErr_SetString(k.convergence, e.what());
    } catch (const Error& e) {
      PyErr_SetString(k.error, e.what());
    } catch (const scenes::SceneFileError& e) {
      PyErr_SetString(k.scene, e.what());
    }
  });
}

}  // namespace riemlab::python
