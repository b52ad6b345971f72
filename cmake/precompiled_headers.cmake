# Precompiled headers: Eigen, the standard library, the engine's headers and Catch2 are parsed
# once per build instead of once per translation unit (about 4 s of every engine-using one).
#
# A PCH is built by a small object library (riemlab_pch_<kind>) and reused by every target of
# that kind, so each is compiled once:
#   eigen   the standard library and Eigen: the renderer (which knows nothing of the engine)
#   engine  that and the engine's headers: the engine, the app's libraries, the benchmarks
#   tests   that and Catch2: the test binaries
# GCC uses a PCH only when the compile flags match the ones it was built with (it warns
# "not used because" under -Winvalid-pch, which CMake adds, and parses the headers instead):
# the owners get the same warning flags and definitions as the code that reuses them.
#
# riemlab_use_pch(<target> <kind>) makes <target> reuse the PCH of <kind>.

set(riemlab_pch_std
  <algorithm> <array> <cmath> <cstddef> <cstdint> <cstdio> <cstdlib> <filesystem> <fstream>
  <functional> <limits> <map> <memory> <numbers> <optional> <random> <set> <span> <sstream>
  <stdexcept> <string> <string_view> <tuple> <type_traits> <utility> <vector>)
set(riemlab_pch_eigen_headers
  <Eigen/Core> <Eigen/Cholesky> <Eigen/Geometry> <Eigen/LU>)
set(riemlab_pch_engine_headers
  [["engine/riemlab.hpp"]] [["engine/bimanual/bimanual.hpp"]] [["engine/io/json.hpp"]])

option(RIEMLAB_PCH "Use precompiled headers" ON)

# The owner of a PCH: an object library of one empty translation unit.
function(riemlab_add_pch kind)
  set(anchor ${CMAKE_BINARY_DIR}/riemlab_pch_anchor.cpp)
  if(NOT EXISTS ${anchor})
    file(WRITE ${anchor} "// Anchors the precompiled headers of riemlab (cmake/precompiled_headers.cmake).\n")
  endif()
  add_library(riemlab_pch_${kind} OBJECT ${anchor})
  target_include_directories(riemlab_pch_${kind} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(riemlab_pch_${kind} PRIVATE ${ARGN} riemlab_warnings)
  target_precompile_headers(riemlab_pch_${kind} PRIVATE ${riemlab_pch_${kind}_list})
endfunction()

if(RIEMLAB_PCH)
  set(riemlab_pch_eigen_list ${riemlab_pch_std} ${riemlab_pch_eigen_headers})
  set(riemlab_pch_engine_list ${riemlab_pch_eigen_list} ${riemlab_pch_engine_headers})
  riemlab_add_pch(eigen Eigen3::Eigen)
  riemlab_add_pch(engine Eigen3::Eigen Threads::Threads)
endif()

function(riemlab_use_pch target kind)
  if(RIEMLAB_PCH)
    target_precompile_headers(${target} REUSE_FROM riemlab_pch_${kind})
  endif()
endfunction()
