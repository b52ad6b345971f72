# The renderer: OpenGL 3.3 core, drawn into whatever context is current (OSMesa offscreen or a GLFW
# window). Depends on Eigen, GL headers, OSMesa, Dear ImGui and stb; on the engine only for its
# file writer (riemlab_files, for PNG files) and for baking a heatmap's field with its vectorised
# S^2 kernels and thread pool (field_grid.cpp).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
find_package(CGAL REQUIRED)
find_package(glfw3 3.3 REQUIRED)

# Sphere meshes: the only CGAL translation unit, in its own library (CGAL's flags stay PRIVATE).
add_library(riemlab_sphere_mesh STATIC sphere_mesh_cgal.cpp)
target_include_directories(riemlab_sphere_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_sphere_mesh PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL riemlab_warnings)

# GLSL from shaders/ embedded as raw string literals at build time, so binaries run from anywhere.
file(GLOB RIEMLAB_SHADER_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
     ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(RIEMLAB_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
string(REPLACE ";" "|" RIEMLAB_SHADER_LIST "${RIEMLAB_SHADER_FILES}")
add_custom_command(
  OUTPUT ${RIEMLAB_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${RIEMLAB_EMBEDDED_SHADERS}
          "-DSHADERS=${RIEMLAB_SHADER_LIST}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${RIEMLAB_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

# Dear ImGui's OpenGL3 backend, compiled here with riemlab's GL table as its loader (Debian's
# prebuilt copy cannot load GL under OSMesa). Linked before -limgui so this copy is the one used.
add_library(riemlab_imgui_gl3 STATIC
  /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
target_compile_definitions(riemlab_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(riemlab_imgui_gl3 PRIVATE
  -include ${CMAKE_CURRENT_SOURCE_DIR}/imgui_gl_loader.h -w)
target_include_directories(riemlab_imgui_gl3 SYSTEM PRIVATE /usr/include/imgui/backends)
target_include_directories(riemlab_imgui_gl3 PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_imgui_gl3 PUBLIC PkgConfig::IMGUI)

add_library(riemlab_render STATIC
  camera.cpp
  colormap.cpp
  field_grid.cpp
  gl_context.cpp
  gl_functions.cpp
  image.cpp
  label_layout.cpp
  offscreen_target.cpp
  osmesa_api.cpp
  osmesa_context.cpp
  overlay.cpp
  flat_batch.cpp
  png_encoder.cpp
  renderer.cpp
  shader.cpp
  svg_writer.cpp
  text_metrics.cpp
  ${RIEMLAB_EMBEDDED_SHADERS}
)
target_include_directories(riemlab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(riemlab_render SYSTEM PUBLIC /usr/include/imgui)
# Link order matters: OSMesa must come before any libGL (none is linked here at all).
target_link_libraries(riemlab_render
  PUBLIC Eigen3::Eigen riemlab_engine riemlab_sphere_mesh riemlab_imgui_gl3 PkgConfig::IMGUI
         PkgConfig::OSMESA PkgConfig::STB riemlab_files
  PRIVATE PkgConfig::PNG riemlab_warnings)
riemlab_use_pch(riemlab_render eigen)

# The window provider, separate so that offscreen binaries never link GLFW.
add_library(riemlab_render_window STATIC glfw_window.cpp)
target_compile_definitions(riemlab_render_window PUBLIC GLFW_INCLUDE_NONE)
target_link_libraries(riemlab_render_window PUBLIC riemlab_render glfw PRIVATE riemlab_warnings)
