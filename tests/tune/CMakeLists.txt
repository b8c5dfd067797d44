isee_add_test(test_tune LABELS "tune" SOURCES cmaes_search_test.cpp LIBS isee_tune nlohmann_json::nlohmann_json)
