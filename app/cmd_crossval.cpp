// Placeholder until this command is built (see its issue). Replaced, never shipped as is.
#include <cstdio>

#include "app/commands.hpp"

namespace riemlab::app {

int run_crossval(Args) {
  std::fprintf(stderr, "riemlab crossval: not built yet\n");
  return 2;
}

}  // namespace riemlab::app
