isee_add_test(test_eval LABELS "hinton;eval" SOURCES fitness_test.cpp evaluate_test.cpp evaluate_lanes_test.cpp gait_settings_test.cpp LIBS hinton_eval)
