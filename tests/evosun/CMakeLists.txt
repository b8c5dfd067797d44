isee_add_test(test_evosun LABELS evosun
  SOURCES blueprint_test.cpp determinism_test.cpp docs_test.cpp end_to_end_test.cpp ens3_params_test.cpp
          evolution_test.cpp selection_test.cpp variation_test.cpp
  LIBS evosun_core)
