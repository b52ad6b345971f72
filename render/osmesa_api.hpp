// The few OSMesa calls riemlab makes, behind plain types: GL/osmesa.h includes GL/gl.h, which
// cannot share a translation unit with GL/glcorearb.h, so it is included by osmesa_api.cpp only
// (osmesa_api_absent.cpp stands in when riemlab is built without OSMesa: render/CMakeLists.txt).
#pragma once

namespace riemlab::render::osmesa {

// Whether riemlab was built with OSMesa.
bool available();

struct Handle;  // an OSMesaContext

// A 3.3 core profile RGBA context with a 24-bit depth buffer, or null.
Handle* create_core_context();
void destroy(Handle* context);
// Binds `context` with `buffer` (width * height * 4 bytes, RGBA8) as its colour buffer.
bool make_current(Handle* context, void* buffer, int width, int height);
void* proc_address(const char* name);

}  // namespace riemlab::render::osmesa
