# The engine's templates compiled once for the manifolds of manifolds.hpp (declared extern in the
# *_extern.hpp headers, which the engine's headers include at their end). A few instantiations
# per file, so that no compiler process needs much memory and two cores share the work.
target_sources(riemlab_engine PRIVATE
  gaussian_spheres.cpp
  gaussian_euclidean.cpp
  gaussian_poses.cpp
  mle.cpp
  product.cpp
  condition_toy.cpp
  condition_poses.cpp
  em.cpp
  time_based_init.cpp
  gmr.cpp
  tpgmm.cpp
  task_parameters.cpp
)
