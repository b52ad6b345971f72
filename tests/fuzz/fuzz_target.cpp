#include "tests/fuzz/fuzz_target.hpp"

#include <cstdio>
#include <cstdlib>

namespace riemlab::fuzz {

void broken_promise(const std::string& what) {
  std::fprintf(stderr, "broken promise: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

std::string error_outcome(const char* message) {
  const std::string m = message;
  if (m.empty()) broken_promise("an error with an empty message");
  return "error: " + m;
}

}  // namespace riemlab::fuzz
