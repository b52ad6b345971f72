// Errors of one row of a batch, named: an engine error raised for row i is rethrown as the same
// type, its message prefixed with the operation and the row ("condition: input 3: ..."), as the
// engine's own batch functions do (engine/manifold/batch.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "engine/errors.hpp"

namespace riemlab::python {

template <class F>
auto indexed(std::string_view operation, std::string_view noun, std::size_t i, F&& f)
    -> decltype(f()) {
  const auto prefix = [&] {
    return std::string(operation) + ": " + std::string(noun) + " " + std::to_string(i) + ": ";
  };
  try {
    return f();
  } catch (const DomainError& e) {
    throw DomainError(prefix() + e.what());
  } catch (const CovarianceError& e) {
    throw CovarianceError(prefix() + e.what());
  } catch (const DimensionError& e) {
    throw DimensionError(prefix() + e.what());
  } catch (const DataError& e) {
    throw DataError(prefix() + e.what());
  } catch (const ConvergenceError& e) {
    throw ConvergenceError(prefix() + e.what());
  }
}

}  // namespace riemlab::python
