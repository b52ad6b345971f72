# The engine: manifolds chosen at run time, the Riemannian Gaussian and its Gauss-Newton
# operations, mixtures; every algorithm compiled once, here, on the run-time Manifold. The typed
# front ends (typed/) are headers over it. Also the I/O (JSON, CSV), the vectorised S^2 batch
# kernels and the thread pool of the batch functions.
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the JSON reader and writer (engine/io/json_*.cpp)

# Reading and writing files safely (size limits, no clobbering): its own small library, because
# the renderer writes PNG files through it and depends on nothing else of the engine.
add_library(riemlab_files STATIC io/input_file.cpp io/output_file.cpp)
target_include_directories(riemlab_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_files PUBLIC Eigen3::Eigen PRIVATE riemlab_warnings)

add_library(riemlab_engine STATIC
  manifold/manifold.cpp
  manifold/factor.cpp
  manifold/factor_kinds.cpp
  manifold/euclidean_factor.cpp
  manifold/sphere2.cpp
  manifold/sphere2_factor.cpp
  manifold/sphere3.cpp
  manifold/sphere3_factor.cpp
  manifold/spd_factor.cpp
  manifold/spd_factor_2.cpp
  manifold/spd_factor_3.cpp
  manifold/spd_factor_n.cpp
  manifold/batch.cpp
  gaussian/covariance_error.cpp
  gaussian/gaussian.cpp
  gaussian/mle.cpp
  gaussian/product.cpp
  gaussian/condition.cpp
  gaussian/batch.cpp
  mixture/gmm.cpp
  mixture/em.cpp
  mixture/kmeans.cpp
  mixture/time_based_init.cpp
  mixture/gmr.cpp
  mixture/task_parameters.cpp
  mixture/tpgmm.cpp
  control/tracking.cpp
  linalg/inverse.cpp
  linalg/symmetric_eigen.cpp
  io/assets.cpp
  io/csv.cpp
  io/json_files.cpp
  io/json_parse.cpp
  io/json_parse_error.cpp
  io/json_text.cpp
  io/json_value.cpp
  io/json_write.cpp
  manifold/simd_sphere2.cpp
  mixture/toy_example.cpp
  parallel/thread_pool.cpp
)
target_include_directories(riemlab_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riemlab_engine PUBLIC Eigen3::Eigen Threads::Threads riemlab_files
                      PRIVATE nlohmann_json::nlohmann_json riemlab_warnings)
riemlab_use_pch(riemlab_engine engine)
riemlab_unity(riemlab_engine)
# The I/O code needs neither Eigen nor the engine's templates; with them precompiled, GCC 12 warns
# falsely (-Warray-bounds) about the std::string operations inlined into json_parse.cpp.
set_source_files_properties(io/assets.cpp io/csv.cpp io/json_files.cpp io/json_parse.cpp
  io/json_parse_error.cpp io/json_text.cpp io/json_value.cpp io/json_write.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
# The S^2 kernels must be branch-free for GCC to vectorise them (without -fno-math-errno std::sqrt
# keeps a branch to the errno-setting library call; without -fno-trapping-math a division selected
# by a condition stays behind a branch), and must not fuse multiply-adds (their AVX-512 build could,
# and the results would no longer be bit for bit the per-point maps'). None of the three flags
# changes a computed value: no reassociation, no fast-math.
# (Their flags differ from the precompiled headers', which GCC would then refuse with a warning.)
set_source_files_properties(manifold/simd_sphere2.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math"
  SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
# The eigensolvers and the LU need only Eigen, not the engine's precompiled header (measured for
# the eigensolvers: without it their compiler needs 200 MB and 3 s less, 674 MB against 874 MB).
set_source_files_properties(linalg/symmetric_eigen.cpp linalg/inverse.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
# Each of these needs 600-780 MB of compiler alone (cmake/unity_build.cmake).
set_source_files_properties(manifold/spd_factor_2.cpp manifold/spd_factor_3.cpp
  manifold/spd_factor_n.cpp control/tracking.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_subdirectory(bimanual)
add_subdirectory(learn)
