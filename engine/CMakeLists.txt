# The engine: manifolds, the Riemannian Gaussian and its Gauss-Newton operations, mixtures.
# Header-only templates for the math (products of manifolds are composed at compile time), plus a
# small compiled part for I/O (JSON, CSV).
add_library(riemlab_engine STATIC
  io/csv.cpp
  io/json.cpp
  mixture/toy_example.cpp
)
target_include_directories(riemlab_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_engine PUBLIC Eigen3::Eigen PRIVATE riemlab_warnings)
add_subdirectory(bimanual)
