riemlab_add_test(test_json SANITIZE UNITY test_json.cpp test_json_parse.cpp)
riemlab_add_test(test_files test_files.cpp)

# The engine's math, one binary per topic (each well under 10 s in Release).
riemlab_add_test(test_reference_maps SANITIZE test_reference_maps.cpp)
riemlab_add_test(test_reference_statistics SANITIZE test_reference_statistics.cpp)
riemlab_add_test(test_manifold_properties SANITIZE test_manifold_properties.cpp test_product_properties.cpp)
riemlab_add_test(test_paper_properties SANITIZE test_paper_properties.cpp)
# The reference's conditioning and the closed Euclidean forms apart from the rest of their topics:
# each product manifold a file uses instantiates the engine again (one file of them all took the
# compiler 2 min and 2.5 GB).
riemlab_add_test(test_reference_conditioning SANITIZE test_reference_conditioning.cpp)
riemlab_add_test(test_euclidean_forms SANITIZE test_euclidean_forms.cpp test_euclidean_forms_6d.cpp)
riemlab_add_test(test_euclidean_conditioning SANITIZE test_euclidean_conditioning.cpp
                 test_euclidean_conditioning_inputs.cpp)
riemlab_add_test(test_errors SANITIZE test_errors.cpp)
# The small linear algebra the engine compiles once or writes out: eigensolver and Cholesky.
riemlab_add_test(test_linalg SANITIZE test_symmetric_eigen.cpp test_cholesky.cpp)
# The vectorised S^2 batch kernels and the fast trigonometry against the per-point functions.
riemlab_add_test(test_batch_kernels SANITIZE test_batch_kernels.cpp)
# The run-time manifold and the engine on it alone: names, limits, properties, user products and
# every reference case through Manifold::parse.
riemlab_add_test(test_runtime SANITIZE test_runtime_manifold.cpp test_runtime_algorithms.cpp
                 test_runtime_reference.cpp LABELS runtime)
# SPD(n), the factor beyond the paper (docs/conventions.md): its maps, its points and errors, and
# every algorithm of the engine on products with it.
riemlab_add_test(test_spd SANITIZE test_spd_maps.cpp test_spd_points.cpp test_spd_statistics.cpp
                 test_spd_mixtures.cpp LABELS spd runtime)
# Tracking control on manifolds (engine/control/): the Euclidean closed form, S2 and S3.
riemlab_add_test(test_tracking SANITIZE test_tracking.cpp LABELS control)
