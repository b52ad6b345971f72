#include "render/gl_functions.hpp"

#include <stdexcept>
#include <string>

namespace riemlab::render {

const GlFunctions* imgui_gl = nullptr;

GlFunctions load_gl_functions(GlProcLoader loader, std::string_view provider) {
  GlFunctions table;
  std::string missing;
#define RIEMLAB_GL_LOAD(type, name)                                               \
  table.name = reinterpret_cast<type>(loader("gl" #name));                        \
  if (table.name == nullptr && missing.empty() && std::string_view(#name) != "ClipControl") \
    missing = "gl" #name;
  RIEMLAB_GL_FUNCTIONS(RIEMLAB_GL_LOAD)
#undef RIEMLAB_GL_LOAD
  if (!missing.empty()) {
    throw std::runtime_error(std::string(provider) + " does not provide " + missing);
  }
  return table;
}

}  // namespace riemlab::render
