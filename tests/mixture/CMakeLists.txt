# Mixtures: GMM, EM, k-means, GMR, task parameters, TP-GMM, the toy example of Sec. IV.
riemlab_add_test(test_mixture_reference test_mixture_reference.cpp LABELS mixture)
riemlab_add_test(test_mixture test_gmm.cpp test_em.cpp test_gmr.cpp test_tpgmm.cpp LABELS mixture)
riemlab_add_test(test_toy_example test_toy_example.cpp LABELS mixture)
