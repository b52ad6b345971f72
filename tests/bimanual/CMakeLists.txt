# The bimanual example of Sec. IV: data (generator, CSV), model, cross-validation, figure numbers.
riemlab_add_test(test_bimanual
  test_figure_data.cpp
  test_pose_model.cpp
  UNITY test_crossval.cpp test_crossval_structure.cpp test_pouring_csv.cpp test_pouring_generator.cpp
  LABELS bimanual)
