// The engine's exceptions. Each message names what was wrong and the offending value, so that a
// user reading it can find the bad input without a debugger.
#pragma once

#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>

namespace riemlab {

// Base of every error the engine raises.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A point that is not on the manifold (e.g. a non-unit vector for S^2), or a Log at the cut locus.
struct DomainError : Error {
  using Error::Error;
};

// A covariance that is not symmetric positive definite.
struct CovarianceError : Error {
  using Error::Error;
};

// Sizes that do not match (data of the wrong dimension, a split that does not fit, ...).
struct DimensionError : Error {
  using Error::Error;
};

// Data the estimate cannot be computed from: no points, zero total weight, negative weights.
struct DataError : Error {
  using Error::Error;
};

// A Gauss-Newton loop that reached its iteration cap, or produced a non-finite step.
struct ConvergenceError : Error {
  using Error::Error;
};

// Rethrows the exception being handled (an Error) as the same type with `prefix` before its
// message: context added on the way up ("fit with K = 4: ...") without losing what kind of error
// it is. Call it only inside a catch block.
[[noreturn]] inline void rethrow_with_prefix(const std::string& prefix) {
  try {
    throw;
  } catch (const DomainError& e) {
    throw DomainError(prefix + e.what());
  } catch (const CovarianceError& e) {
    throw CovarianceError(prefix + e.what());
  } catch (const DimensionError& e) {
    throw DimensionError(prefix + e.what());
  } catch (const ConvergenceError& e) {
    throw ConvergenceError(prefix + e.what());
  } catch (const DataError& e) {
    throw DataError(prefix + e.what());
  } catch (const Error& e) {
    throw Error(prefix + e.what());
  }
}

// Formats a number for messages with enough digits to tell it from its neighbours.
inline std::string format(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

// Formats a vector or matrix compactly for messages: "(0.1, 0.2, 0.3)" or "[[1, 0], [0, 1]]".
template <class Derived>
std::string format(const Eigen::DenseBase<Derived>& m) {
  std::ostringstream out;
  out.precision(17);
  if (m.cols() == 1) {
    out << '(';
    for (Eigen::Index i = 0; i < m.rows(); ++i) out << (i ? ", " : "") << m(i, 0);
    out << ')';
    return out.str();
  }
  out << '[';
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << (i ? ", [" : "[");
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << (j ? ", " : "") << m(i, j);
    out << ']';
  }
  out << ']';
  return out.str();
}

}  // namespace riemlab
