cmake_minimum_required(VERSION 3.25)
project(riemlab VERSION 0.1.0 LANGUAGES CXX)

# riemlab: imitation learning on Riemannian manifolds (Zeestraten et al., RA-L 2017).
# Layers, each in its own folder: engine (math, no drawing) <- render (OpenGL 3.3 core) <- app.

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

# Warnings for the project's own code only (third-party headers are included as SYSTEM).
add_library(riemlab_warnings INTERFACE)
target_compile_options(riemlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(RIEMLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(app)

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
