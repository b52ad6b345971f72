// numpy arrays in and out of the module: what an argument may be, and the messages when it is not.
//
// Points, tangent vectors and other rows are float64 arrays, one row each:
//   (N, w)  a batch of N rows (N may be 0);
//   (w,)    one row; the result then has no batch axis either;
//   for w = 1 also (N,) for a batch of N != 1 (and (1,) is one row, as above), and a plain
//   number for one row.
// Lists and tuples are read as numpy would read them. float32, float16 and integer arrays (and
// bools) are converted to float64, which holds all of their values exactly (int64 beyond 2^53
// rounds, as numpy's own conversion does); other dtypes (complex, longdouble, strings, objects)
// are refused with a TypeError naming the argument. Non-contiguous, byte-swapped or misaligned
// arrays are copied. A wrong shape is a riemlab.DimensionError naming the argument and the shape
// expected. The engine checks the values (NaN, points off the manifold, ...).
//
// A batch of N rows of width w in numpy's C order is, in memory, the engine's w x N column-major
// matrix (engine/manifold/batch.hpp): columns() hands it to the engine in place. Matrices (d, d)
// are row-major in numpy and column-major in Eigen: matrix() and put_matrix() transpose.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace riemlab::python {

namespace py = pybind11;

// Every pointer handed to the engine is aligned for doubles (numpy can make views at odd byte
// offsets, which are copied).
inline constexpr std::size_t kRowAlignment = alignof(double);

// An argument read as rows of doubles; `holder` keeps the (possibly converted) data alive.
struct RowsArg {
  py::array_t<double> holder;
  const double* data = nullptr;
  std::size_t n = 0;       // rows
  Eigen::Index width = 0;  // numbers per row
  bool single = false;     // given as one row: results drop the batch axis

  // The rows as the columns of a width x n matrix, in place.
  Eigen::Map<const Eigen::MatrixXd> columns() const {
    return {data, width, static_cast<Eigen::Index>(n)};
  }
  // All the numbers as one vector (one row, or the n numbers of read_vector), in place.
  Eigen::Map<const Eigen::VectorXd> vector() const {
    return {data, width * static_cast<Eigen::Index>(n)};
  }
  std::span<const double> numbers() const { return {data, n * static_cast<std::size_t>(width)}; }
  // A (d, d) argument (read_matrix) as an Eigen matrix: the same numbers, column-major.
  Eigen::MatrixXd matrix() const;
};

// A batch of rows of `width` (or one row), described in messages as `what` ("points of S2").
RowsArg read_rows(py::handle value, const char* name, int width, std::string_view what);

// Exactly one row: shape (width,), or a number when width is 1.
RowsArg read_row(py::handle value, const char* name, int width, std::string_view what);

// A d x d matrix, shape (d, d) (for d = 1 also a number or shape (1,)).
RowsArg read_matrix(py::handle value, const char* name, int d, std::string_view what);

// A stack of d x d matrices, shape (N, d, d) (or one, (d, d)): each matrix one row of d * d numbers,
// row-major.
RowsArg read_matrices(py::handle value, const char* name, int d, std::string_view what);

// A vector of `length` numbers, shape (length,) (any length when length < 0).
RowsArg read_vector(py::handle value, const char* name, std::ptrdiff_t length,
                    std::string_view what);

// New float64 arrays, aligned to kRowAlignment: (n, width) or, when single, (width,); (n,);
// (n, d, d) or (d, d). Each refuses (MemoryError) a size beyond half the machine's memory.
py::array_t<double> new_rows(std::size_t n, int width, bool single, const char* what);
py::array_t<double> new_vector(std::size_t n);
py::array_t<double> new_matrices(std::size_t n, int d, bool single);
double* data_of(py::array_t<double>& a);

// The rows of a new (n, width) array as the columns of a width x n matrix, in place.
inline Eigen::Map<Eigen::MatrixXd> columns_of(py::array_t<double>& a, Eigen::Index width,
                                              std::size_t n) {
  return {data_of(a), width, static_cast<Eigen::Index>(n)};
}

// An Eigen matrix into d x d row-major doubles (numpy's (d, d)); a vector or matrix as a new array.
void put_matrix(const Eigen::MatrixXd& m, double* out);
py::array_t<double> vector_array(const Eigen::VectorXd& v, const char* what);
py::array_t<double> matrix_array(const Eigen::MatrixXd& m);

// An integer argument in [low, high] (TypeError for a non-integer, ValueError out of range).
std::int64_t read_integer(py::handle value, const char* name, std::int64_t low, std::int64_t high);
// A seed in [0, 2^64 - 1].
std::uint64_t read_seed(py::handle value, const char* name);

// Raises MemoryError if `bytes` (what `what` needs) exceed half the physical memory.
void check_allocation(double bytes, const char* what);

}  // namespace riemlab::python
