# The Python module `riemlab` (pybind11): the engine and the figures with numpy arrays
# (docs/python.md). Built as build/python/riemlab.cpython-*.so, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import riemlab'
# works from the build tree; tested by pytest through ctest (python/tests, label "python");
# installed by `cmake --install build --component python` into RIEMLAB_PYTHON_INSTALL_DIR.
#
# Debian 12: pybind11-dev (2.10), python3-dev, python3-numpy, python3-pytest. The Python is
# Debian's /usr/bin/python3 unless RIEMLAB_PYTHON says otherwise (a pyenv python on the PATH has
# none of Debian's packages).

if(EXISTS /usr/bin/python3)
  set(riemlab_default_python /usr/bin/python3)
else()
  set(riemlab_default_python python3)
endif()
set(RIEMLAB_PYTHON "${riemlab_default_python}" CACHE FILEPATH
    "The Python the module is built for and tested with")
set(Python_EXECUTABLE "${RIEMLAB_PYTHON}")
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "riemlab Python module: pybind11 not found. Install pybind11-dev "
                      "(scripts/install-deps.sh), or configure with -DRIEMLAB_BUILD_PYTHON=OFF.")
endif()
execute_process(COMMAND "${Python_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE riemlab_no_numpy
                OUTPUT_QUIET ERROR_QUIET)
if(riemlab_no_numpy)
  message(FATAL_ERROR "riemlab Python module: ${Python_EXECUTABLE} cannot import numpy. Install "
                      "python3-numpy (scripts/install-deps.sh), or -DRIEMLAB_BUILD_PYTHON=OFF.")
endif()

# The bindings call the run-time engine (riemlab::Manifold and the algorithms on it, compiled once
# in riemlab_engine), so one set of sources serves every manifold: no per-manifold code
# (docs/python.md, "Supported manifolds"). The project's static libraries go into a shared
# object: the top-level CMakeLists.txt compiles them position independent when this module is
# built.
#
# Each source file is small and does one thing, but every translation unit that includes pybind11
# costs 8-12 s of compiler whatever it holds (pybind11's headers and their instantiations; the
# optimisation level makes no difference), so the files are compiled in groups, one translation
# unit each (a CMake unity build: no two files may define the same name in their anonymous
# namespaces). A group of the heavier files stays under 800 MB of compiler memory.
set(riemlab_python_groups core manifolds gaussians mixtures frames learn figures)
set(riemlab_python_core src/module.cpp src/arrays.cpp src/errors.cpp src/json_objects.cpp
                        src/bind_common.cpp)
set(riemlab_python_manifolds src/manifold_maps.cpp src/bind_manifolds.cpp src/bind_reports.cpp)
set(riemlab_python_gaussians src/bind_gaussian.cpp src/bind_gaussian_batch.cpp
                             src/bind_estimates.cpp src/bind_conditioning.cpp)
set(riemlab_python_mixtures src/bind_gmm.cpp src/bind_gmm_fitting.cpp src/bind_gmr.cpp)
set(riemlab_python_frames src/bind_task_parameters.cpp src/bind_tpgmm.cpp src/bind_toy.cpp
                          src/bind_tracking.cpp)
set(riemlab_python_learn src/learn_arguments.cpp src/demonstrations_input.cpp
                         src/bind_demonstrations.cpp src/bind_model_file.cpp
                         src/bind_frames_file.cpp src/bind_fit.cpp)
set(riemlab_python_figures src/bind_figures.cpp src/render_worker.cpp)
set(riemlab_python_sources "")
foreach(group IN LISTS riemlab_python_groups)
  set_source_files_properties(${riemlab_python_${group}} PROPERTIES UNITY_GROUP ${group})
  list(APPEND riemlab_python_sources ${riemlab_python_${group}})
endforeach()
pybind11_add_module(riemlab_python MODULE NO_EXTRAS ${riemlab_python_sources})
set_target_properties(riemlab_python PROPERTIES
  UNITY_BUILD ON UNITY_BUILD_MODE GROUP
  OUTPUT_NAME riemlab
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_include_directories(riemlab_python PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(riemlab_python PRIVATE riemlab_figures riemlab_scenes riemlab_render
                                             riemlab_engine riemlab_warnings)
# -O2, not Release's -O3: the bindings are glue around the engine (compiled at -O3 in its own
# library), and no optimisation level changes a value (no fast-math). The static libraries'
# symbols stay inside.
target_compile_options(riemlab_python PRIVATE $<$<CONFIG:Release>:-O2>)
# No precompiled header: with six translation units it saves nothing (measured from scratch,
# CCACHE_DISABLE=1: 121 s of CPU with one of pybind11, Eigen and the engine's headers, 123 s
# without), and it would be 266 MB more to write and read.
target_link_options(riemlab_python PRIVATE -Wl,--exclude-libs,ALL)

# Installation: the Debian python3's dist-packages under the prefix (/usr/local by default:
# /usr/local/lib/python3.11/dist-packages, which Debian's python3 searches; for the prefix /usr,
# /usr/lib/python3/dist-packages). Another prefix: set PYTHONPATH to the folder (docs/python.md).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(riemlab_default_site "lib/python3/dist-packages")
else()
  set(riemlab_default_site "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
endif()
set(RIEMLAB_PYTHON_INSTALL_DIR "${riemlab_default_site}" CACHE STRING
    "Where `cmake --install` puts the module, relative to the prefix (or absolute)")
install(TARGETS riemlab_python LIBRARY DESTINATION "${RIEMLAB_PYTHON_INSTALL_DIR}" COMPONENT python)

if(RIEMLAB_BUILD_TESTS)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE riemlab_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(riemlab_no_pytest)
    message(FATAL_ERROR "riemlab Python tests: ${Python_EXECUTABLE} cannot import pytest. "
                        "Install python3-pytest (scripts/install-deps.sh).")
  endif()
  # C++ results the Python tests must equal bit for bit.
  add_executable(riemlab_python_crosscheck tests/crosscheck.cpp)
  target_link_libraries(riemlab_python_crosscheck PRIVATE riemlab_engine riemlab_warnings)
  riemlab_use_pch(riemlab_python_crosscheck engine)
  if(DEFINED RIEMLAB_REFERENCE_DIR)
    set(riemlab_reference "${RIEMLAB_REFERENCE_DIR}")
  else()
    set(riemlab_reference "${PROJECT_SOURCE_DIR}/tests/reference")
  endif()
  set(riemlab_test_environment
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1"
    "RIEMLAB_REFERENCE_DIR=${riemlab_reference}"
    "RIEMLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "RIEMLAB_CROSSCHECK=$<TARGET_FILE:riemlab_python_crosscheck>"
    "RIEMLAB_PROGRAM=$<TARGET_FILE:riemlab>")
  if(RIEMLAB_SANITIZE)
    # The interpreter is not instrumented: the sanitizer runtimes must be loaded first.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE riemlab_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE riemlab_ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND riemlab_test_environment "LD_PRELOAD=${riemlab_asan}:${riemlab_ubsan}"
         "ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0")
  endif()
  # One ctest test per test file.
  file(GLOB riemlab_python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py")
  foreach(test_file IN LISTS riemlab_python_tests)
    get_filename_component(test_name "${test_file}" NAME_WE)
    add_test(NAME "python: ${test_name}"
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
             WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties("python: ${test_name}" PROPERTIES
      ENVIRONMENT "${riemlab_test_environment}" LABELS python)
  endforeach()
endif()
