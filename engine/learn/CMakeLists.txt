# Learning from a user's demonstrations: their CSV file, fitting a GMM or TP-GMM (K by BIC), the
# model and frames files, and the synthetic reach data set riemlab ships. Compiled into
# riemlab_engine.
target_sources(riemlab_engine PRIVATE
  demonstrations.cpp
  fit.cpp
  frames_file.cpp
  model_file.cpp
  reproduce.cpp
  reach_generator.cpp
)
