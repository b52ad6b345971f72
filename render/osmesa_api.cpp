// The only file that includes GL/osmesa.h.
#include "render/osmesa_api.hpp"

#include <GL/osmesa.h>

namespace riemlab::render::osmesa {

bool available() { return true; }

Handle* create_core_context() {
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,   24,
                            OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS,   0,
                            OSMESA_PROFILE,      OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  return reinterpret_cast<Handle*>(OSMesaCreateContextAttribs(attributes, nullptr));
}

void destroy(Handle* context) {
  if (context != nullptr) OSMesaDestroyContext(reinterpret_cast<OSMesaContext>(context));
}

bool make_current(Handle* context, void* buffer, int width, int height) {
  return OSMesaMakeCurrent(reinterpret_cast<OSMesaContext>(context), buffer, GL_UNSIGNED_BYTE,
                           width, height) == GL_TRUE;
}

void* proc_address(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace riemlab::render::osmesa
