isee_add_test(test_tune LABELS "tune" SOURCES cmaes_search_test.cpp LIBS evosun_core nlohmann_json::nlohmann_json)
