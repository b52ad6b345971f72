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

# The supported manifolds, in the order riemlab.manifolds() lists them: R^1 ... R^6, S^2, S^3, every
# product the project uses, and R2xR3 (the output of the project's conditioning of R2xR1xR3 on
# its R1). Products are written as in the paper, factors R1 ... R6, S2, S3. A marginal or a
# conditioning is offered when its sub-products are in the list. Every manifold costs 13-60 s of
# compiler CPU time (docs/python.md, "Supported manifolds"): the list is what the project needs,
# not every product.
set(RIEMLAB_PYTHON_MANIFOLDS
  R1 R2 R3 R4 R5 R6 S2 S3
  R1xS2 S2xR1 R1xS3 S2xS2 R1xR2 R3xS3 R2xR3
  R2xR1xR3 R3xS3xR3 R3xS3xR3xS3 R3xS3xS2xR1)

# The translation units that instantiate them: each string is one unit holding some parts of some
# manifolds (KEY.core, KEY.mixtures, KEY.splits; erased_impl.hpp), packed so that the build
# parallelises and no compiler process needs much more than 800 MB. Every part of every manifold
# appears once.
set(RIEMLAB_PYTHON_UNITS
  "R1.core R1.mixtures R1.splits R2.core R2.mixtures R2.splits"
  "R3.core R3.mixtures R3.splits"
  "R4.core R4.mixtures R4.splits"
  "R5.core R5.mixtures R5.splits"
  "R6.core R6.mixtures R6.splits"
  "S2.core S2.mixtures S2.splits"
  "S3.core S3.mixtures S3.splits"
  "R1xS2.core R1xS2.mixtures" "R1xS2.splits"
  "S2xR1.core S2xR1.mixtures" "S2xR1.splits"
  "R1xS3.core R1xS3.mixtures" "R1xS3.splits"
  "S2xS2.core S2xS2.mixtures" "S2xS2.splits"
  "R1xR2.core R1xR2.mixtures" "R1xR2.splits"
  "R3xS3.core R3xS3.mixtures" "R3xS3.splits"
  "R2xR3.core R2xR3.mixtures" "R2xR3.splits"
  "R2xR1xR3.core R2xR1xR3.mixtures" "R2xR1xR3.splits"
  "R3xS3xR3.core R3xS3xR3.mixtures" "R3xS3xR3.splits"
  "R3xS3xR3xS3.core" "R3xS3xR3xS3.mixtures" "R3xS3xR3xS3.splits"
  "R3xS3xS2xR1.core" "R3xS3xS2xR1.mixtures" "R3xS3xS2xR1.splits"
)

# Generated into python/generated/: manifold_declarations.hpp (manifold_api<M>() and kSupported<M>
# of every manifold, the list of their dimensions), manifold_table.inc (the table), units/*.cpp.
set(riemlab_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
function(riemlab_python_type key out_type out_dim)
  string(REPLACE "x" ";" factors "${key}")
  set(dim 0)
  foreach(f IN LISTS factors)
    if(f MATCHES "^R([1-6])$")
      math(EXPR dim "${dim} + ${CMAKE_MATCH_1}")
    elseif(f STREQUAL "S2")
      math(EXPR dim "${dim} + 2")
    elseif(f STREQUAL "S3")
      math(EXPR dim "${dim} + 3")
    else()
      message(FATAL_ERROR "RIEMLAB_PYTHON_MANIFOLDS: ${key}: unknown factor ${f} (R1 ... R6, S2, S3)")
    endif()
  endforeach()
  list(LENGTH factors count)
  if(count EQUAL 1)
    set(type "riemlab::${key}")
  else()
    list(TRANSFORM factors PREPEND "riemlab::")
    string(REPLACE ";" ", " joined "${factors}")
    set(type "riemlab::Product<${joined}>")
  endif()
  set(${out_type} "${type}" PARENT_SCOPE)
  set(${out_dim} "${dim}" PARENT_SCOPE)
endfunction()

set(riemlab_declarations "")
set(riemlab_table "")
set(riemlab_dims "")
foreach(key IN LISTS RIEMLAB_PYTHON_MANIFOLDS)
  riemlab_python_type("${key}" type dim)
  string(APPEND riemlab_declarations "template <>\nconst ManifoldApi& manifold_api<${type}>();\n"
                                     "template <>\ninline constexpr bool kSupported<${type}> = true;\n")
  string(APPEND riemlab_table "    &manifold_api<${type}>(),  // ${key}\n")
  list(APPEND riemlab_dims ${dim})
endforeach()
list(REMOVE_DUPLICATES riemlab_dims)
list(SORT riemlab_dims COMPARE NATURAL)
set(riemlab_dim_list ${riemlab_dims})
list(TRANSFORM riemlab_dims PREPEND "X(")
list(TRANSFORM riemlab_dims APPEND ")")
string(REPLACE ";" " " riemlab_dims "${riemlab_dims}")
file(CONFIGURE OUTPUT "${riemlab_generated}/manifold_declarations.hpp" CONTENT
"// Generated by python/CMakeLists.txt from RIEMLAB_PYTHON_MANIFOLDS. Do not edit.
#pragma once

namespace riemlab::python {

${riemlab_declarations}
}  // namespace riemlab::python

#define RIEMLAB_PYTHON_DIMENSIONS(X) ${riemlab_dims}
" @ONLY)
file(CONFIGURE OUTPUT "${riemlab_generated}/manifold_table.inc" CONTENT
"// Generated by python/CMakeLists.txt from RIEMLAB_PYTHON_MANIFOLDS. Do not edit.
${riemlab_table}" @ONLY)

set(riemlab_unit_sources "")
set(riemlab_parts_seen "")
foreach(unit IN LISTS RIEMLAB_PYTHON_UNITS)
  string(REPLACE " " ";" parts "${unit}")
  set(body_core "")
  set(body_mixtures "")
  set(body_splits "")
  foreach(item IN LISTS parts)
    if(NOT item MATCHES "^([A-Za-z0-9]+)\\.(core|mixtures|splits)$")
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: '${item}' is not KEY.core, KEY.mixtures or KEY.splits")
    endif()
    set(key "${CMAKE_MATCH_1}")
    set(part "${CMAKE_MATCH_2}")
    if(NOT key IN_LIST RIEMLAB_PYTHON_MANIFOLDS)
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${key} is not in RIEMLAB_PYTHON_MANIFOLDS")
    endif()
    if(item IN_LIST riemlab_parts_seen)
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${item} appears twice")
    endif()
    list(APPEND riemlab_parts_seen "${item}")
    riemlab_python_type("${key}" type dim)
    string(TOUPPER "${part}" macro)
    string(APPEND body_${part} "RIEMLAB_PYTHON_${macro}(${type})\n")
  endforeach()
  # Each part's header just before its instantiations: a class instantiated by a core part then
  # instantiates only the core members, and the other parts add theirs one by one.
  set(content "")
  foreach(part core mixtures splits)
    if(body_${part})
      string(APPEND content "\n#include \"python/src/erased_${part}.hpp\"\n${body_${part}}")
    endif()
  endforeach()
  # Named after its manifolds (and its parts, when it holds only some of one manifold's).
  string(REGEX REPLACE "\\.(core|mixtures|splits)" "" keys "${parts}")
  list(REMOVE_DUPLICATES keys)
  string(REPLACE ";" "_" name "${keys}")
  list(LENGTH keys key_count)
  list(LENGTH parts part_count)
  if(key_count EQUAL 1 AND NOT part_count EQUAL 3)
    string(REGEX REPLACE "[A-Za-z0-9]+\\." "" part_names "${parts}")
    string(REPLACE ";" "-" part_names "${part_names}")
    string(APPEND name "-${part_names}")
  endif()
  set(source "${riemlab_generated}/units/${name}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT
"// Generated by python/CMakeLists.txt from RIEMLAB_PYTHON_UNITS: ${unit}. Do not edit.
${content}" @ONLY)
  list(APPEND riemlab_unit_sources "${source}")
endforeach()
# checked_covariance (engine/gaussian/gaussian.hpp, declared extern in erased_impl.hpp) for every
# matrix size of the manifolds: the costliest template to compile, 3-10 s each (its eigensolver,
# for the error message), so each is compiled once, in a unit of its own; the engine's own
# (engine/instantiations/covariance_*.cpp: 1, 2, 3, 9 and 12) are not compiled again.
set(riemlab_engine_covariances 1 2 3 9 12)
foreach(dim IN LISTS riemlab_dim_list)
  if(dim IN_LIST riemlab_engine_covariances)
    continue()
  endif()
  set(source "${riemlab_generated}/units/covariance-${dim}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT
"// Generated by python/CMakeLists.txt: checked_covariance of ${dim} x ${dim} matrices. Do not edit.
#include \"engine/gaussian/gaussian.hpp\"

template Eigen::Matrix<double, ${dim}, ${dim}> riemlab::checked_covariance(
    const Eigen::Matrix<double, ${dim}, ${dim}>&, std::string_view);
" @ONLY)
  list(APPEND riemlab_unit_sources "${source}")
endforeach()
foreach(key IN LISTS RIEMLAB_PYTHON_MANIFOLDS)
  foreach(part core mixtures splits)
    if(NOT "${key}.${part}" IN_LIST riemlab_parts_seen)
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${key}.${part} is missing")
    endif()
  endforeach()
endforeach()

# The project's static libraries go into a shared object: the top-level CMakeLists.txt compiles
# them position independent when this module is built.

pybind11_add_module(riemlab_python MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/errors.cpp
  src/json_objects.cpp
  src/manifold_table.cpp
  src/bind_common.cpp
  src/bind_manifolds.cpp
  src/bind_gaussians.cpp
  src/bind_mixtures.cpp
  src/bind_toy.cpp
  src/bind_figures.cpp
  src/render_worker.cpp
  ${riemlab_unit_sources}
)
set_target_properties(riemlab_python PROPERTIES
  OUTPUT_NAME riemlab
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_include_directories(riemlab_python PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(riemlab_python PRIVATE riemlab_figures riemlab_scenes riemlab_render
                                             riemlab_engine riemlab_warnings)
# -O2 (not Release's -O3): the module's templates compile faster and use less memory, and no
# optimisation level changes a value (no fast-math). The static libraries' symbols stay inside.
target_compile_options(riemlab_python PRIVATE $<$<CONFIG:Release>:-O2>)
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
