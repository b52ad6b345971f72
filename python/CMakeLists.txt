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
# manifolds (erased_impl.hpp), packed so that the build parallelises and no compiler process needs
# more than 800 MB (python/tools/compile_costs.py measures them). The parts of a manifold KEY:
#   KEY.core          Table I, the Gaussian, MLE, product, task parameters (erased_core.hpp)
#   KEY.mixtures      EM and its initialisations (erased_mixtures.hpp)
#   KEY.splits        marginals, and which code conditions on a split (erased_splits.hpp)
#   KEY.conditionals  conditioning and GMR on every split, for a product only
#                     (erased_conditionals.hpp); or KEY.conditionals1of2 and KEY.conditionals2of2
#                     (any N: KEY.conditionalsIofN for I = 1 .. N), the splits dealt to N units
#   KEY               all of them, the conditionals in one part
# Every part of every manifold appears once.
set(RIEMLAB_PYTHON_UNITS
  "R1 R2"
  R3 R4 R5 R6 S2 S3
  "R1xS2.core R1xS2.mixtures" "R1xS2.splits R1xS2.conditionals"
  "S2xR1.core S2xR1.mixtures" "S2xR1.splits S2xR1.conditionals"
  "R1xS3.core R1xS3.mixtures" "R1xS3.splits R1xS3.conditionals"
  "S2xS2.core S2xS2.mixtures" "S2xS2.splits S2xS2.conditionals"
  "R1xR2.core R1xR2.mixtures" "R1xR2.splits R1xR2.conditionals"
  "R3xS3.core R3xS3.mixtures" "R3xS3.splits R3xS3.conditionals"
  "R2xR3.core R2xR3.mixtures" "R2xR3.splits R2xR3.conditionals"
  "R2xR1xR3.core R2xR1xR3.mixtures" "R2xR1xR3.splits R2xR1xR3.conditionals"
  "R3xS3xR3.core R3xS3xR3.mixtures" "R3xS3xR3.splits R3xS3xR3.conditionals"
  "R3xS3xR3xS3.core" "R3xS3xR3xS3.mixtures R3xS3xR3xS3.splits"
  "R3xS3xR3xS3.conditionals1of3" "R3xS3xR3xS3.conditionals2of3" "R3xS3xR3xS3.conditionals3of3"
  "R3xS3xS2xR1.core" "R3xS3xS2xR1.mixtures R3xS3xS2xR1.splits"
  "R3xS3xS2xR1.conditionals1of2" "R3xS3xS2xR1.conditionals2of2"
)

# Generated into python/generated/: manifold_declarations.hpp (manifold_api<M>(), kSupported<M> and
# kConditionalParts<M> of every manifold), manifold_table.inc (the table), units/*.cpp.
set(riemlab_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
function(riemlab_python_type key out_type)
  string(REPLACE "x" ";" factors "${key}")
  foreach(f IN LISTS factors)
    if(NOT f MATCHES "^(R[1-6]|S2|S3)$")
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
endfunction()

# The units, read: every part once, each manifold's regression parts numbered 1 .. N.
set(riemlab_units_parts "")  # one entry per unit: its parts, separated by '|'
set(riemlab_parts_seen "")
foreach(unit IN LISTS RIEMLAB_PYTHON_UNITS)
  string(REPLACE " " ";" items "${unit}")
  set(parts "")
  foreach(item IN LISTS items)
    if(item MATCHES "^[A-Za-z0-9]+$")
      set(key "${item}")
      set(expanded "${key}.core" "${key}.mixtures" "${key}.splits")
      if(key MATCHES "x")
        list(APPEND expanded "${key}.conditionals")
      endif()
    elseif(item MATCHES "^([A-Za-z0-9]+)\\.(core|mixtures|splits|conditionals([1-9]of[1-9])?)$")
      set(key "${CMAKE_MATCH_1}")
      set(expanded "${item}")
    else()
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: '${item}' is not KEY, KEY.core, KEY.mixtures, "
                          "KEY.splits, KEY.conditionals or KEY.conditionalsIofN")
    endif()
    if(NOT key IN_LIST RIEMLAB_PYTHON_MANIFOLDS)
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${key} is not in RIEMLAB_PYTHON_MANIFOLDS")
    endif()
    foreach(part IN LISTS expanded)
      if(part MATCHES "\\.conditionals" AND NOT key MATCHES "x")
        message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${part}: ${key} is not a product, so it has "
                            "no splits to condition on")
      endif()
      if(part IN_LIST riemlab_parts_seen)
        message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${part} appears twice")
      endif()
      list(APPEND riemlab_parts_seen "${part}")
    endforeach()
    list(APPEND parts ${expanded})
  endforeach()
  string(REPLACE ";" "|" parts "${parts}")
  list(APPEND riemlab_units_parts "${parts}")
endforeach()

set(riemlab_declarations "")
set(riemlab_table "")
foreach(key IN LISTS RIEMLAB_PYTHON_MANIFOLDS)
  riemlab_python_type("${key}" type)
  foreach(part core mixtures splits)
    if(NOT "${key}.${part}" IN_LIST riemlab_parts_seen)
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${key}.${part} is missing")
    endif()
  endforeach()
  string(APPEND riemlab_declarations "template <>\nconst ManifoldApi& manifold_api<${type}>();\n"
                                     "template <>\ninline constexpr bool kSupported<${type}> = true;\n")
  if(key MATCHES "x")
    set(conditional_parts 0)
    foreach(part IN LISTS riemlab_parts_seen)
      if(part MATCHES "^${key}\\.conditionals(([1-9])of([1-9]))?$")
        set(n 1)
        if(CMAKE_MATCH_1)
          set(n "${CMAKE_MATCH_3}")
          if(CMAKE_MATCH_2 GREATER n)
            message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${part}: no part ${CMAKE_MATCH_2} of ${n}")
          endif()
        endif()
        if(conditional_parts AND NOT conditional_parts EQUAL n)
          message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${key}'s conditionals are in parts of ${n} "
                              "and in parts of ${conditional_parts}")
        endif()
        set(conditional_parts ${n})
      endif()
    endforeach()
    if(NOT conditional_parts)
      message(FATAL_ERROR "RIEMLAB_PYTHON_UNITS: ${key}.conditionals is missing")
    endif()
    if(conditional_parts GREATER 1)
      foreach(i RANGE 1 ${conditional_parts})
        if(NOT "${key}.conditionals${i}of${conditional_parts}" IN_LIST riemlab_parts_seen)
          message(FATAL_ERROR
                  "RIEMLAB_PYTHON_UNITS: ${key}.conditionals${i}of${conditional_parts} is missing")
        endif()
      endforeach()
      string(APPEND riemlab_declarations "template <>\ninline constexpr unsigned "
                                         "kConditionalParts<${type}> = ${conditional_parts};\n")
    endif()
  endif()
  string(APPEND riemlab_table "    &manifold_api<${type}>(),  // ${key}\n")
endforeach()
file(CONFIGURE OUTPUT "${riemlab_generated}/manifold_declarations.hpp" CONTENT
"// Generated by python/CMakeLists.txt from RIEMLAB_PYTHON_MANIFOLDS. Do not edit.
#pragma once

namespace riemlab::python {

${riemlab_declarations}
}  // namespace riemlab::python
" @ONLY)
file(CONFIGURE OUTPUT "${riemlab_generated}/manifold_table.inc" CONTENT
"// Generated by python/CMakeLists.txt from RIEMLAB_PYTHON_MANIFOLDS. Do not edit.
${riemlab_table}" @ONLY)

set(riemlab_unit_sources "")
foreach(unit parts IN ZIP_LISTS RIEMLAB_PYTHON_UNITS riemlab_units_parts)
  string(REPLACE "|" ";" parts "${parts}")
  foreach(kind core mixtures splits conditionals)
    set(body_${kind} "")
  endforeach()
  set(keys "")
  foreach(part IN LISTS parts)
    string(REGEX MATCH "^([A-Za-z0-9]+)\\.([a-z]+)([1-9]?)" unused "${part}")
    set(key "${CMAKE_MATCH_1}")
    set(kind "${CMAKE_MATCH_2}")
    list(APPEND keys "${key}")
    riemlab_python_type("${key}" type)
    if(kind STREQUAL "conditionals")
      set(index 0)
      if(CMAKE_MATCH_3)
        math(EXPR index "${CMAKE_MATCH_3} - 1")
      endif()
      string(APPEND body_conditionals "RIEMLAB_PYTHON_CONDITIONALS(${index}, ${type})\n")
    else()
      string(TOUPPER "${kind}" macro)
      string(APPEND body_${kind} "RIEMLAB_PYTHON_${macro}(${type})\n")
    endif()
  endforeach()
  # Each part's header just before its instantiations: a class instantiated by a core part then
  # instantiates only the core members, and the other parts add theirs one by one.
  set(content "")
  foreach(kind core mixtures splits conditionals)
    if(body_${kind})
      string(APPEND content "\n#include \"python/src/erased_${kind}.hpp\"\n${body_${kind}}")
    endif()
  endforeach()
  # Named after its manifolds (and its parts, when it holds only some of one manifold's).
  list(REMOVE_DUPLICATES keys)
  string(REPLACE ";" "_" name "${keys}")
  list(LENGTH keys key_count)
  if(key_count EQUAL 1 AND NOT unit MATCHES "^[A-Za-z0-9]+$")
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
# Units of an earlier list are removed, so that the folder holds what is compiled.
file(GLOB riemlab_stale_units "${riemlab_generated}/units/*.cpp")
list(REMOVE_ITEM riemlab_stale_units ${riemlab_unit_sources})
if(riemlab_stale_units)
  file(REMOVE ${riemlab_stale_units})
endif()

# The generated units: an object library of their own, compiled as the module's files are
# (position independent, hidden visibility, -O2), so that they can have their own precompiled
# header: the standard library, Eigen, the engine and erased_impl.hpp, the classes the units
# instantiate, without pybind11, which they do not include, and without the part headers, whose
# member definitions must come only where a unit includes them (erased_impl.hpp says why). It
# saves each unit 1-2.5 s of parsing (S2 8.9 s -> 6.6 s).
add_library(riemlab_python_units OBJECT ${riemlab_unit_sources})
target_include_directories(riemlab_python_units PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(riemlab_python_units PRIVATE riemlab_engine riemlab_warnings)
set_target_properties(riemlab_python_units PROPERTIES
  CXX_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
target_compile_options(riemlab_python_units PRIVATE $<$<CONFIG:Release>:-O2>)
if(RIEMLAB_PCH)
  target_precompile_headers(riemlab_python_units PRIVATE
    ${riemlab_pch_eigen_list} [["engine/riemlab.hpp"]] [["engine/gaussian/batch.hpp"]]
    [["engine/manifold/batch.hpp"]] [["python/src/erased_impl.hpp"]])
endif()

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
)
set_target_properties(riemlab_python PROPERTIES
  OUTPUT_NAME riemlab
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_include_directories(riemlab_python PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(riemlab_python PRIVATE riemlab_python_units riemlab_figures riemlab_scenes
                                             riemlab_render riemlab_engine riemlab_warnings)
# -O2 (not Release's -O3): the module's templates compile faster and use less memory, and no
# optimisation level changes a value (no fast-math). The static libraries' symbols stay inside.
target_compile_options(riemlab_python PRIVATE $<$<CONFIG:Release>:-O2>)
# The binding files' own precompiled header (their flags are not the engine PCH's: -O2, hidden
# visibility): pybind11 (first, as Python.h wants), the standard library, Eigen and the engine
# (engine/riemlab.hpp; not the JSON and bimanual headers of the engine's PCH, which two files
# use: without them this PCH's compiler needs 771 MB, not 820); it saves each of them 2-3 s of
# parsing pybind11. Not for the generated units (riemlab_python_units above), which do not
# include pybind11: with it, each took 3 s and 200 MB more (R6: 21.9 s and 1010 MB against
# 18.8 s and 802 MB).
if(RIEMLAB_PCH)
  target_precompile_headers(riemlab_python PRIVATE
    <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h> ${riemlab_pch_eigen_list}
    [["engine/riemlab.hpp"]])
endif()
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
