// Placeholder until this command is built (see its issue). Replaced, never shipped as is.
#include <cstdio>

#include "app/commands.hpp"

namespace riemlab::app {

int run_render(Args) {
  std::fprintf(stderr, "riemlab render: not built yet\n");
  return 2;
}

}  // namespace riemlab::app
