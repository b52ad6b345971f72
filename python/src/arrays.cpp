#include "python/src/arrays.hpp"

#include <unistd.h>

#include <cstring>
#include <limits>
#include <string>

#include "engine/errors.hpp"

namespace riemlab::python {
namespace {

using Float64 = py::array_t<double, py::array::c_style>;

bool aligned(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % kRowAlignment == 0; }

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

[[noreturn]] void refuse_dtype(const char* name, const std::string& got) {
  throw py::type_error(std::string(name) + ": expected real numbers (float64; float32, float16, "
                       "integer and bool arrays are converted to float64), got " + got);
}

// `value` as a C-contiguous, native, aligned float64 array (a copy when needed).
py::array_t<double> as_float64(py::handle value, const char* name) {
  if (Float64::check_(value)) {
    auto a = py::reinterpret_borrow<py::array_t<double>>(value);
    if (aligned(a.data())) return a;
  }
  py::array a;
  if (py::isinstance<py::array>(value)) {
    a = py::reinterpret_borrow<py::array>(value);
  } else {
    try {
      a = py::module_::import("numpy").attr("asarray")(value);
    } catch (py::error_already_set& e) {
      throw py::type_error(std::string(name) + ": cannot be read as an array of numbers (" +
                           py::str(value.get_type().attr("__name__")).cast<std::string>() +
                           ": " + e.what() + ")");
    }
  }
  const char kind = a.dtype().kind();
  if (kind == 'f') {
    if (a.dtype().itemsize() > 8)
      refuse_dtype(name, "an array of dtype " + py::str(a.dtype()).cast<std::string>() +
                             " (converting it to float64 would lose precision)");
  } else if (kind != 'i' && kind != 'u' && kind != 'b') {
    refuse_dtype(name, (py::isinstance<py::array>(value) ? "an array of dtype "
                                                         : std::string("values of dtype ")) +
                           py::str(a.dtype()).cast<std::string>());
  }
  auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!converted) throw py::error_already_set();
  py::array_t<double> out = std::move(converted);
  if (!aligned(out.data())) {  // a C-contiguous view at an odd offset: copy into new memory
    py::array_t<double> copy(std::vector<py::ssize_t>(out.shape(), out.shape() + out.ndim()));
    if (!aligned(copy.data()) && copy.size() > 0)
      throw std::runtime_error("numpy returned memory not aligned for doubles");
    std::memcpy(copy.mutable_data(), out.data(), sizeof(double) * out.size());
    out = std::move(copy);
  }
  return out;
}

RowsArg rows_arg(py::array_t<double> a, std::size_t n, Eigen::Index width, bool single) {
  const double* data = a.data();
  return RowsArg{std::move(a), data, n, width, single};
}

std::string expected_rows(int width) {
  const std::string w = std::to_string(width);
  if (width == 1) return "an array of shape (N, 1), (N,) or (1,), or a number";
  return "an array of shape (N, " + w + ") or (" + w + ",)";
}

}  // namespace

RowsArg read_rows(py::handle value, const char* name, int width, std::string_view what) {
  py::array_t<double> a = as_float64(value, name);
  const py::ssize_t w = width;
  const py::ssize_t n = a.ndim() >= 1 ? a.shape(0) : 1;  // (read before `a` is moved)
  if (a.ndim() == 2 && a.shape(1) == w) return rows_arg(std::move(a), n, width, false);
  if (a.ndim() == 1 && n == w) return rows_arg(std::move(a), 1, width, true);
  if (a.ndim() == 1 && width == 1) return rows_arg(std::move(a), n, width, false);
  if (a.ndim() == 0 && width == 1) return rows_arg(std::move(a), 1, width, true);
  throw DimensionError(std::string(name) + ": expected " + expected_rows(width) + " (" +
                       std::string(what) + "), got shape " + shape_text(a));
}

RowsArg read_row(py::handle value, const char* name, int width, std::string_view what) {
  py::array_t<double> a = as_float64(value, name);
  if ((a.ndim() == 1 && a.shape(0) == width) || (a.ndim() == 0 && width == 1))
    return rows_arg(std::move(a), 1, width, true);
  throw DimensionError(std::string(name) + ": expected one row of shape (" +
                       std::to_string(width) + ",)" + (width == 1 ? " or a number" : "") + " (" +
                       std::string(what) + "), got shape " + shape_text(a));
}

RowsArg read_matrix(py::handle value, const char* name, int d, std::string_view what) {
  py::array_t<double> a = as_float64(value, name);
  if ((a.ndim() == 2 && a.shape(0) == d && a.shape(1) == d) ||
      (d == 1 && (a.ndim() == 0 || (a.ndim() == 1 && a.shape(0) == 1))))
    return rows_arg(std::move(a), d, d, true);
  throw DimensionError(std::string(name) + ": expected a matrix of shape (" + std::to_string(d) +
                       ", " + std::to_string(d) + ") (" + std::string(what) + "), got shape " +
                       shape_text(a));
}

RowsArg read_matrices(py::handle value, const char* name, int d, std::string_view what) {
  py::array_t<double> a = as_float64(value, name);
  if (a.ndim() == 3 && a.shape(1) == d && a.shape(2) == d) {
    const py::ssize_t n = a.shape(0);
    return rows_arg(std::move(a), n, d * d, false);
  }
  if (a.ndim() == 2 && a.shape(0) == d && a.shape(1) == d)
    return rows_arg(std::move(a), 1, d * d, true);
  throw DimensionError(std::string(name) + ": expected matrices of shape (N, " + std::to_string(d) +
                       ", " + std::to_string(d) + ") (" + std::string(what) + "), got shape " +
                       shape_text(a));
}

RowsArg read_vector(py::handle value, const char* name, std::ptrdiff_t length,
                    std::string_view what) {
  py::array_t<double> a = as_float64(value, name);
  if (a.ndim() == 1 && (length < 0 || a.shape(0) == length)) {
    const py::ssize_t n = a.shape(0);
    return rows_arg(std::move(a), n, 1, false);
  }
  throw DimensionError(std::string(name) + ": expected a vector of shape (" +
                       (length < 0 ? std::string("N") : std::to_string(length)) + ",) (" +
                       std::string(what) + "), got shape " + shape_text(a));
}

void check_allocation(double bytes, const char* what) {
  static const double limit =
      0.5 * static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (bytes > limit) {
    PyErr_SetString(PyExc_MemoryError,
                    (std::string(what) + " would need " + format(bytes / 1e9) +
                     " GB, more than half of this machine's memory (" + format(2 * limit / 1e9) +
                     " GB)").c_str());
    throw py::error_already_set();
  }
}

namespace {

py::array_t<double> new_array(std::vector<py::ssize_t> shape, const char* what) {
  double count = 1;
  for (py::ssize_t s : shape) count *= static_cast<double>(s);
  check_allocation(count * sizeof(double), what);
  py::array_t<double> a(shape);
  if (!aligned(a.data()) && a.size() > 0) {
    // numpy's allocator did not align: take an aligned view into a slightly larger buffer.
    py::array_t<double> big(static_cast<py::ssize_t>(a.size() + kRowAlignment / sizeof(double)));
    const std::size_t skip = (kRowAlignment - reinterpret_cast<std::uintptr_t>(big.data()) % kRowAlignment) /
                             sizeof(double);
    py::object view = big[py::slice(static_cast<py::ssize_t>(skip),
                                    static_cast<py::ssize_t>(skip) + a.size(), 1)];
    a = view.attr("reshape")(py::tuple(py::cast(shape))).cast<py::array_t<double>>();
  }
  return a;
}

}  // namespace

py::array_t<double> new_rows(std::size_t n, int width, bool single, const char* what) {
  if (single) return new_array({width}, what);
  return new_array({static_cast<py::ssize_t>(n), width}, what);
}

py::array_t<double> new_vector(std::size_t n) {
  return new_array({static_cast<py::ssize_t>(n)}, "the result");
}

py::array_t<double> new_matrices(std::size_t n, int d, bool single) {
  if (single) return new_array({d, d}, "the result");
  return new_array({static_cast<py::ssize_t>(n), d, d}, "the result");
}

double* data_of(py::array_t<double>& a) { return a.mutable_data(); }

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::MatrixXd RowsArg::matrix() const { return Eigen::Map<const RowMajor>(data, width, width); }

void put_matrix(const Eigen::MatrixXd& m, double* out) {
  Eigen::Map<RowMajor>(out, m.rows(), m.cols()) = m;
}

py::array_t<double> vector_array(const Eigen::VectorXd& v, const char* what) {
  py::array_t<double> out = new_rows(1, static_cast<int>(v.size()), true, what);
  Eigen::Map<Eigen::VectorXd>(data_of(out), v.size()) = v;
  return out;
}

py::array_t<double> matrix_array(const Eigen::MatrixXd& m) {
  py::array_t<double> out = new_matrices(1, static_cast<int>(m.rows()), true);
  put_matrix(m, data_of(out));
  return out;
}

std::int64_t read_integer(py::handle value, const char* name, std::int64_t low, std::int64_t high) {
  const std::string range = "[" + std::to_string(low) + ", " + std::to_string(high) + "]";
  if (PyBool_Check(value.ptr()) || PyFloat_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(std::string(name) + ": expected an integer in " + range + ", got " +
                         py::repr(value).cast<std::string>());
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (v == -1 && PyErr_Occurred()) throw py::error_already_set();
  if (overflow != 0 || v < low || v > high)
    throw py::value_error(std::string(name) + ": expected an integer in " + range + ", got " +
                          py::repr(index).cast<std::string>());
  return v;
}

std::uint64_t read_seed(py::handle value, const char* name) {
  const std::string expected = std::string(name) + ": expected an integer in [0, 2**64 - 1], got ";
  if (PyBool_Check(value.ptr()) || PyFloat_Check(value.ptr()) || !PyIndex_Check(value.ptr()))
    throw py::type_error(expected + py::repr(value).cast<std::string>());
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) throw py::error_already_set();
  const unsigned long long v = PyLong_AsUnsignedLongLong(index.ptr());
  if (v == static_cast<unsigned long long>(-1) && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(expected + py::repr(index).cast<std::string>());
  }
  return v;
}

}  // namespace riemlab::python
