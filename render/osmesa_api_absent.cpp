// Built instead of osmesa_api.cpp when OSMesa was not found at configure time (Mesa removed it in
// release 25.1; render/CMakeLists.txt): the headless choice (headless_context.hpp) then never
// offers OSMesa, and an OsmesaContext cannot be made.
#include "render/osmesa_api.hpp"

namespace riemlab::render::osmesa {

bool available() { return false; }
Handle* create_core_context() { return nullptr; }
void destroy(Handle*) {}
bool make_current(Handle*, void*, int, int) { return false; }
void* proc_address(const char*) { return nullptr; }

}  // namespace riemlab::render::osmesa
