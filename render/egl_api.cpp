// The only file that includes EGL's headers (render/egl_api.hpp says what it makes).
#include "render/egl_api.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>

namespace riemlab::render::egl {

struct Handle {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

// Contexts alive per display: eglGetPlatformDisplay returns one display per platform and device,
// shared by every context on it, so it is terminated when its last context goes.
std::mutex displays_mutex;
std::map<EGLDisplay, int> contexts_on;

Handle* hold(EGLDisplay display, EGLContext context) {
  const std::lock_guard lock(displays_mutex);
  ++contexts_on[display];
  return new Handle{display, context};
}

// Whether the space-separated extension list names `name`.
bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == name) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

std::string last_error(const char* step) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("EGL: ") + step + " failed (error " + code + ")";
}

template <typename F>
F function(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// An initialised display of `platform` for `native` (a device, or the default display), or none.
EGLDisplay platform_display(EGLenum platform, void* native) {
  const auto get_display = function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_display == nullptr) return EGL_NO_DISPLAY;
  EGLDisplay display = get_display(platform, native, nullptr);
  if (display == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  return eglInitialize(display, &major, &minor) == EGL_TRUE ? display : EGL_NO_DISPLAY;
}

// A 3.3 core context on an initialised display, current without a surface; throws naming the
// step that failed.
EGLContext core_context(EGLDisplay display) {
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
    throw std::runtime_error("EGL: the display has no EGL_KHR_surfaceless_context");
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw std::runtime_error(last_error("eglBindAPI(OpenGL)"));
  // Configs exist only for pbuffers here (the default window bit finds none); the context never
  // draws into a surface of its own.
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(display, config_attributes, &config, 1, &configs) != EGL_TRUE || configs < 1) {
    if (!has_extension(extensions, "EGL_KHR_no_config_context"))
      throw std::runtime_error("EGL: no OpenGL config, and no EGL_KHR_no_config_context");
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) throw std::runtime_error(last_error("eglCreateContext(OpenGL 3.3 core)"));
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    const std::string error = last_error("eglMakeCurrent without a surface");
    eglDestroyContext(display, context);
    throw std::runtime_error(error);
  }
  return context;
}

// A GPU: the first EGL device with a DRM node (Mesa's software device has none), if the client
// library can enumerate devices. Sets `platform` to its description.
EGLDisplay gpu_display(std::string& platform) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_device") || !has_extension(client, "EGL_EXT_device_enumeration"))
    return EGL_NO_DISPLAY;
  const auto query_devices = function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto query_string = function<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (query_devices == nullptr || query_string == nullptr) return EGL_NO_DISPLAY;
  constexpr EGLint kMaxDevices = 16;
  EGLDeviceEXT devices[kMaxDevices];
  EGLint count = 0;
  if (query_devices(kMaxDevices, devices, &count) != EGL_TRUE) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < count; ++i) {
    if (!has_extension(query_string(devices[i], EGL_EXTENSIONS), "EGL_EXT_device_drm")) continue;
    const EGLDisplay display = platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i]);
    if (display == EGL_NO_DISPLAY) continue;
    const char* file = query_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
    platform = std::string("device ") + (file != nullptr ? file : "?");
    return display;
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

bool available() { return true; }

Handle* create_core_context(std::string& platform) {
  std::string gpu_failure;
  if (const EGLDisplay display = gpu_display(platform); display != EGL_NO_DISPLAY) {
    try {
      return hold(display, core_context(display));
    } catch (const std::runtime_error& e) {
      gpu_failure = " (the GPU's " + platform + ": " + e.what() + ")";
    }
  }
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
    throw std::runtime_error("EGL: no GPU device and no EGL_MESA_platform_surfaceless" + gpu_failure);
  const EGLDisplay display = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY)
    throw std::runtime_error(last_error("initialising the surfaceless platform") + gpu_failure);
  platform = "surfaceless";
  return hold(display, core_context(display));
}

void destroy(Handle* handle) {
  if (handle == nullptr) return;
  if (eglGetCurrentContext() == handle->context)
    eglMakeCurrent(handle->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(handle->display, handle->context);
  {
    const std::lock_guard lock(displays_mutex);
    if (--contexts_on[handle->display] == 0) {
      contexts_on.erase(handle->display);
      eglTerminate(handle->display);
    }
  }
  if (eglGetCurrentContext() == EGL_NO_CONTEXT) eglReleaseThread();
  delete handle;
}

bool make_current(Handle* handle) {
  return eglMakeCurrent(handle->display, EGL_NO_SURFACE, EGL_NO_SURFACE, handle->context) == EGL_TRUE;
}

void* proc_address(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

}  // namespace riemlab::render::egl
