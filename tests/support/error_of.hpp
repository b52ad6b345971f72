// The message of the exception of a given type that a call throws, for tests that check what an
// error says.
#pragma once

#include <string>

namespace riemlab::test {

// The what() of the exception of type E thrown by f, or "(no exception)" if f returned.
template <class E, class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace riemlab::test
