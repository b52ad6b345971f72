#include "python/src/json_objects.hpp"

#include <string>

namespace riemlab::python {

namespace py = pybind11;
using namespace pybind11::literals;

py::object to_python(const json::Value& v) {
  return py::module_::import("json").attr("loads")(json::dump(v, -1));
}

json::Value from_python(py::handle value, const char* argument, const std::string& source) {
  if (py::isinstance<py::str>(value)) return json::parse(value.cast<std::string>(), source);
  // numpy arrays and scalars become lists and numbers; anything else JSON cannot hold is refused.
  const py::cpp_function plain([argument](py::handle o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error(std::string(argument) + ": a value of type " +
                         py::str(o.get_type().attr("__name__")).cast<std::string>() +
                         " cannot be written as JSON");
  });
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(value, "allow_nan"_a = false, "default"_a = plain)
               .cast<std::string>();
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_ValueError))  // NaN, infinity, a circular reference
      throw py::value_error(std::string(argument) + ": cannot be written as JSON (" +
                            py::str(e.value()).cast<std::string>() + ")");
    throw;
  }
  return json::parse(text, source);
}

}  // namespace riemlab::python
