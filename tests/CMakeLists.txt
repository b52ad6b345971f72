# The test suite: Catch2 v2 through ctest. One folder per layer; each registers its own binaries
# with riemlab_add_test(). Reference numbers are read at test time from ../shared/reference/
# beside the repository, or from the snapshot in tests/reference/ when that is absent.
find_package(Catch2 2 REQUIRED)
include(Catch)

if(EXISTS "${PROJECT_SOURCE_DIR}/../shared/reference/statistics.json")
  set(riemlab_default_reference "${PROJECT_SOURCE_DIR}/../shared/reference")
else()
  set(riemlab_default_reference "${PROJECT_SOURCE_DIR}/tests/reference")
endif()
set(RIEMLAB_REFERENCE_DIR "${riemlab_default_reference}" CACHE PATH
    "Folder holding the independent reference numbers (manifold_maps.json, statistics.json)")
message(STATUS "riemlab tests: reference numbers from ${RIEMLAB_REFERENCE_DIR}")

add_library(riemlab_test_support STATIC support/reference.cpp support/random.cpp)
target_link_libraries(riemlab_test_support PUBLIC riemlab_engine Catch2::Catch2 PRIVATE riemlab_warnings)
target_compile_definitions(riemlab_test_support PUBLIC
  RIEMLAB_REFERENCE_DIR="${RIEMLAB_REFERENCE_DIR}"
  RIEMLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The tests' own translation units at -O1, not Release's -O3: they compile in about a third less
# time (test_mixture_reference.cpp 14.5 s -> 9.1 s) and the suite still runs in seconds. No
# optimisation level changes a value here (SSE2 arithmetic, no -ffast-math, no FMA), so the
# tests see the numbers of the Release libraries they link, which stay at -O3. The precompiled
# header gets the same flag: GCC keeps the optimisation level a header was parsed with for every
# function defined in it, so a -O3 PCH would compile the tests' Eigen and engine code at -O3.
set(riemlab_test_optimization $<$<CONFIG:Release>:-O1>)

# One precompiled header for every test binary: the engine's (cmake/precompiled_headers.cmake)
# and Catch2.
set(riemlab_pch_tests_list ${riemlab_pch_engine_list} <catch2/catch.hpp>)
if(RIEMLAB_PCH)
  riemlab_add_pch(tests Eigen3::Eigen Threads::Threads Catch2::Catch2)
  target_compile_options(riemlab_pch_tests PRIVATE ${riemlab_test_optimization})
endif()
target_compile_options(riemlab_test_support PRIVATE ${riemlab_test_optimization})
riemlab_use_pch(riemlab_test_support tests)

# What `make sanitize-ci` (CI's sanitizer stage) builds and runs: every test added with SANITIZE
# (built by this one target, so that its binaries compile in parallel; run by `ctest -L '(^|,)sanitize(,|$)'`).
add_custom_target(riemlab_sanitize_ci)

# riemlab_add_test(NAME SOURCES... [SANITIZE] [LIBS libs...] [LABELS labels...]
#                  [ENVIRONMENT VAR=value] [UNITY sources...]): a Catch2 binary whose test cases each
# become a ctest test, run with ENVIRONMENT if given; SANITIZE puts it in CI's sanitizer stage. The UNITY sources, light files each of which costs little more
# than parsing its headers, are compiled as one translation unit (a CMake unity build: they must
# not define the same names in their anonymous namespaces).
function(riemlab_add_test name)
  cmake_parse_arguments(ARG "SANITIZE" "ENVIRONMENT" "LIBS;LABELS;UNITY" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} ${ARG_UNITY})
  if(ARG_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    set_source_files_properties(${ARG_UNPARSED_ARGUMENTS} TARGET_DIRECTORY ${name}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
  target_link_libraries(${name} PRIVATE riemlab_test_support Catch2::Catch2WithMain riemlab_warnings ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${riemlab_test_optimization})
  riemlab_use_pch(${name} tests)
  set(properties "")
  if(ARG_SANITIZE)
    list(APPEND ARG_LABELS sanitize)
    add_dependencies(riemlab_sanitize_ci ${name})
  endif()
  if(ARG_LABELS)
    # One label naming them all, "learn,sanitize": catch_discover_tests hands its properties on
    # through a command line that drops a list's separators, so a second label would be lost.
    # `ctest -L` matches a regular expression anywhere in it (-L learn, -L '(^|,)sanitize(,|$)').
    list(JOIN ARG_LABELS "," labels)
    list(APPEND properties LABELS "${labels}")
  endif()
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  # --warn NoTests: a ctest test whose name matches no test case fails instead of passing empty
  # (a ';' in a test case's name splits it into two names that match nothing).
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
                       PROPERTIES ${properties})
endfunction()

foreach(area engine mixture learn render figures gui bimanual app build)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
add_subdirectory(fuzz)
