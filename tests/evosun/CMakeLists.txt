set(evosun_test_sources
  blueprint_test.cpp determinism_test.cpp docs_test.cpp end_to_end_test.cpp ens3_params_test.cpp
  evolution_test.cpp selection_test.cpp variation_test.cpp cmaes_population_test.cpp)
# Cross-check with hinton's validator once hinton/core is built in the same tree.
list(APPEND evosun_test_sources hinton_compat_test.cpp)
isee_add_test(test_evosun LABELS evosun SOURCES ${evosun_test_sources} LIBS evosun_core evosun_store)
