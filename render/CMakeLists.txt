# The renderer: OpenGL 3.3 core, drawn into whatever context is current (offscreen: OSMesa or EGL;
# or a GLFW window). Depends on Eigen, GL headers, Dear ImGui and stb, and on OSMesa or EGL or both;
# on the engine only for its file writer (riemlab_files, for PNG files) and for baking a heatmap's
# field with its vectorised S^2 kernels and thread pool (field_grid.cpp).
#
# Headless rendering: each of OSMesa (libosmesa6-dev) and EGL (libegl-dev) is built in when found,
# and chosen at run time (headless_context.hpp). Mesa removed OSMesa in 25.1: without it, EGL's
# surfaceless platform draws the same pictures. RIEMLAB_OSMESA / RIEMLAB_EGL=OFF leave one out
# even where it is installed (to build and test as a machine without it would).
option(RIEMLAB_OSMESA "Build the OSMesa headless backend when libosmesa6-dev is installed" ON)
option(RIEMLAB_EGL "Build the EGL headless backend when libegl-dev is installed" ON)
set(riemlab_have_osmesa OFF)
set(riemlab_have_egl OFF)
if(RIEMLAB_OSMESA)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  set(riemlab_have_osmesa ${OSMESA_FOUND})
endif()
if(RIEMLAB_EGL)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  set(riemlab_have_egl ${EGL_FOUND})
endif()
if(NOT riemlab_have_osmesa AND NOT riemlab_have_egl)
  message(FATAL_ERROR "riemlab: headless rendering needs OSMesa (libosmesa6-dev) or EGL (libegl-dev); "
                      "scripts/install-deps.sh installs both")
endif()
set(riemlab_headless_sources headless_context.cpp osmesa_context.cpp egl_context.cpp)
set(riemlab_headless_libraries "")
if(riemlab_have_osmesa)
  list(APPEND riemlab_headless_sources osmesa_api.cpp)
  list(APPEND riemlab_headless_libraries PkgConfig::OSMESA)
else()
  list(APPEND riemlab_headless_sources osmesa_api_absent.cpp)
endif()
if(riemlab_have_egl)
  list(APPEND riemlab_headless_sources egl_api.cpp)
  list(APPEND riemlab_headless_libraries PkgConfig::EGL)
else()
  list(APPEND riemlab_headless_sources egl_api_absent.cpp)
endif()
message(STATUS "riemlab: headless backends: OSMesa ${riemlab_have_osmesa}, EGL ${riemlab_have_egl}")
# For the tests, which run the offscreen ones once more under EGL when it is built in.
set(RIEMLAB_HEADLESS_OSMESA ${riemlab_have_osmesa} PARENT_SCOPE)
set(RIEMLAB_HEADLESS_EGL ${riemlab_have_egl} PARENT_SCOPE)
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
  chart_layout.cpp
  chart_lines.cpp
  chart_overlay.cpp
  colorbar_layout.cpp
  colormap.cpp
  field_grid.cpp
  gl_context.cpp
  gl_functions.cpp
  image.cpp
  label_layout.cpp
  label_obstacles.cpp
  offscreen_target.cpp
  ${riemlab_headless_sources}
  overlay.cpp
  flat_batch.cpp
  png_encoder.cpp
  renderer.cpp
  shader.cpp
  svg_writer.cpp
  text_metrics.cpp
  ticks.cpp
  ${RIEMLAB_EMBEDDED_SHADERS}
)
target_include_directories(riemlab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(riemlab_render SYSTEM PUBLIC /usr/include/imgui)
# Link order matters: OSMesa must come before any libGL (none is linked here at all; libEGL, from
# glvnd, exports no GL function, and every GL call goes through the loaded table).
target_link_libraries(riemlab_render
  PUBLIC Eigen3::Eigen riemlab_engine riemlab_sphere_mesh riemlab_imgui_gl3 PkgConfig::IMGUI
         ${riemlab_headless_libraries} PkgConfig::STB riemlab_files
  PRIVATE PkgConfig::PNG riemlab_warnings)
riemlab_use_pch(riemlab_render eigen)
riemlab_unity(riemlab_render)
# The system's OSMesa and EGL headers declare GL prototypes that riemlab's own GL table
# (gl_functions.hpp) names too: the files including them are compiled alone.
set_source_files_properties(osmesa_api.cpp osmesa_api_absent.cpp egl_api.cpp egl_api_absent.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# The window provider, separate so that offscreen binaries never link GLFW.
add_library(riemlab_render_window STATIC glfw_window.cpp)
target_compile_definitions(riemlab_render_window PUBLIC GLFW_INCLUDE_NONE)
target_link_libraries(riemlab_render_window PUBLIC riemlab_render glfw PRIVATE riemlab_warnings)
