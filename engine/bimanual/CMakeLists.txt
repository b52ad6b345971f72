# The bimanual pouring example of Sec. IV (data generator, CSV, model, cross-validation, figure
# numbers). Compiled into riemlab_engine, so every engine user (app, tests, bench) has it.
target_sources(riemlab_engine PRIVATE
  bimanual_json.cpp
  box_statistics.cpp
  crossval.cpp
  figure_data.cpp
  pose_model.cpp
  pouring_csv.cpp
  pouring_generator.cpp
)
