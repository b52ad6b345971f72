# Benchmarks (Google Benchmark): `make bench`. Every bench_*.cpp here joins the one binary, so a
# layer adds its workloads by adding a file.
find_package(benchmark REQUIRED)
file(GLOB RIEMLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(riemlab_bench ${RIEMLAB_BENCH_SOURCES} kernel_floor.cpp allocation_counter.cpp)
# The floor of the S^2 kernels is compiled exactly like the kernels (engine/CMakeLists.txt).
set_source_files_properties(kernel_floor.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math"
  SKIP_PRECOMPILE_HEADERS ON)
target_include_directories(riemlab_bench PRIVATE ${PROJECT_SOURCE_DIR})
# The allocation counter replaces malloc: no precompiled header (it must see nothing of Eigen).
set_source_files_properties(allocation_counter.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(riemlab_bench PRIVATE riemlab_engine riemlab_figures benchmark::benchmark_main
                      riemlab_warnings)
riemlab_use_pch(riemlab_bench engine)
# bench_io.cpp parses the largest JSON file of the tree, tests/reference/statistics.json.
set_source_files_properties(bench_io.cpp PROPERTIES
  COMPILE_DEFINITIONS "RIEMLAB_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
if(TARGET riemlab_render)
  target_link_libraries(riemlab_bench PRIVATE riemlab_render)
endif()
