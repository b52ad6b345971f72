// Placeholder until this command is built (see its issue). Replaced, never shipped as is.
#include <cstdio>

#include "app/commands.hpp"

namespace riemlab::app {

int run_figures(Args) {
  std::fprintf(stderr, "riemlab figures: not built yet\n");
  return 2;
}

}  // namespace riemlab::app
