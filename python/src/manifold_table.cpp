// The table of every manifold the module supports, in the order of the list in
// python/CMakeLists.txt (generated into manifold_table.inc).
#include <string_view>

#include "python/src/manifold_api.hpp"

namespace riemlab::python {

std::span<const ManifoldApi* const> all_manifolds() {
  static const ManifoldApi* const table[] = {
#include "python/generated/manifold_table.inc"
  };
  return table;
}

const ManifoldApi* find_manifold(std::string_view key) {
  for (const ManifoldApi* m : all_manifolds())
    if (m->key() == key) return m;
  return nullptr;
}

}  // namespace riemlab::python
