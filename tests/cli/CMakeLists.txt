isee_add_test(test_cli LABELS "cli" SOURCES binaries_test.cpp eval_cmd_test.cpp pick_gait_test.cpp shipped_gaits_test.cpp view_cmd_test.cpp replicate_test.cpp course_flags_test.cpp robust_test.cpp tune_test.cpp tune_params_test.cpp demo_scaling_test.cpp gait_rejections_test.cpp LIBS isee_common nlohmann_json::nlohmann_json)
add_dependencies(test_cli isee evosun hinton yars)
