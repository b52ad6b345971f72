// The few EGL calls riemlab makes, behind plain types, so that EGL's headers stay in egl_api.cpp
// (or egl_api_absent.cpp when riemlab is built without EGL: render/CMakeLists.txt). A headless
// OpenGL 3.3 core context without any window system: on a GPU's device platform
// (EGL_EXT_platform_device) when a device with a DRM node exists, otherwise on Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless, llvmpipe). The context has no surface:
// it draws into framebuffer objects only (EGL_KHR_surfaceless_context).
#pragma once

#include <string>

namespace riemlab::render::egl {

// Whether riemlab was built with EGL.
bool available();

struct Handle;  // an EGLDisplay and an EGLContext

// A 3.3 core profile context, current on this thread on return. `platform` is set to what was
// used: "device /dev/dri/renderD128" or "surfaceless". Throws std::runtime_error naming the step
// that failed (no EGL display, no config, no core context, ...).
Handle* create_core_context(std::string& platform);
void destroy(Handle* context);
// Makes the context current (no surface). False if EGL refuses.
bool make_current(Handle* context);
void* proc_address(const char* name);

}  // namespace riemlab::render::egl
