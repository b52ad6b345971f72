# A user's demonstrations end to end in the engine (engine/learn/): the CSV, fitting by BIC, the
# model and frames files, reproducing, the reach data generator.
riemlab_add_test(test_learn SANITIZE test_demonstrations.cpp test_models.cpp LABELS learn)
