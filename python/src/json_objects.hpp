// JSON values between the engine (riemlab::json::Value) and Python objects, through Python's own
// json module, so that a dict read here is exactly what json.load gives for the same text and a
// scene given as a dict means what the same scene file means.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "engine/io/json.hpp"

namespace riemlab::python {

// json.loads(json::dump(v)): dicts, lists, str, int, float, bool, None.
pybind11::object to_python(const json::Value& v);

// A dict (or list, numbers, ... numpy arrays and scalars included) or a str holding JSON text, as
// a parsed document named `source` in error messages. A value JSON cannot hold (NaN, an object
// that is not a dict/list/str/number/bool/None) is a TypeError or ValueError naming `argument`.
json::Value from_python(pybind11::handle value, const char* argument, const std::string& source);

}  // namespace riemlab::python
