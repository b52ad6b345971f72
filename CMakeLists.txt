cmake_minimum_required(VERSION 3.25)
project(riemlab VERSION 0.1.0 LANGUAGES CXX)

# riemlab: imitation learning on Riemannian manifolds (Zeestraten et al., RA-L 2017).
# Layers, each in its own folder, each using only those below it (docs/architecture.md):
#   engine (math, no drawing) <- render (OpenGL 3.3 core) <- scenes (scene files, figures)
#   <- app (the riemlab program: command line, explorer) and python (the module).

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RIEMLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIEMLAB_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RIEMLAB_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(RIEMLAB_BUILD_PYTHON "Build the Python module riemlab (pybind11) and its tests" ON)
option(RIEMLAB_CCACHE "Compile through ccache when it is installed" ON)

# ccache, when installed and no other launcher is given. With precompiled headers it needs the
# sloppiness pch_defines,time_macros (else every translation unit using a PCH misses the cache),
# -fpch-preprocess, the stale .gch removed before a PCH is rebuilt and a checksum of the new one
# written beside it for ccache to hash instead (cmake/ccache-launcher.sh says why); all are set
# here, also for -DCMAKE_CXX_COMPILER_LAUNCHER=ccache.
if(RIEMLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(RIEMLAB_CCACHE_PROGRAM ccache)
  if(RIEMLAB_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${RIEMLAB_CCACHE_PROGRAM})
  endif()
endif()
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "(^|/)ccache$")
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${PROJECT_SOURCE_DIR}/cmake/ccache-launcher.sh ${CMAKE_CXX_COMPILER_LAUNCHER})
  add_compile_options(-fpch-preprocess)
  message(STATUS "riemlab: compiling through ccache")
else()
  # Only the launcher writes a PCH's checksum: one left by an earlier configuration with ccache
  # would describe a .gch that a build without it replaces, and mislead ccache once it is back.
  file(GLOB_RECURSE riemlab_stale_pch_sums "${CMAKE_BINARY_DIR}/*.gch.sum")
  if(riemlab_stale_pch_sums)
    file(REMOVE ${riemlab_stale_pch_sums})
  endif()
endif()

# The Python module is a shared library linking the project's static libraries: every translation
# unit is compiled position independent, with one flag for all (a precompiled header is used only
# by code compiled with the flags it was built with; -fPIC for libraries and -fPIE for programs
# would leave half of them without).
if(RIEMLAB_BUILD_PYTHON)
  add_compile_options(-fPIC)
endif()

# Warnings for the project's own code only (third-party headers are included as SYSTEM).
add_library(riemlab_warnings INTERFACE)
target_compile_options(riemlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(RIEMLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
include(cmake/precompiled_headers.cmake)
include(cmake/unity_build.cmake)

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(scenes)
add_subdirectory(app)
include(cmake/install.cmake)

if(RIEMLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIEMLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RIEMLAB_BUILD_PYTHON)
  add_subdirectory(python)
endif()
