isee_add_test(test_analysis LABELS "analysis" SOURCES speed_test.cpp spectrum_test.cpp sweep_test.cpp export_test.cpp simplify_test.cpp plot_test.cpp gait_metadata_test.cpp gait_check_test.cpp net_size_test.cpp spread_test.cpp robustness_test.cpp course_term_test.cpp LIBS isee_analysis hinton_io hinton_local_sim yars_load)
add_dependencies(test_analysis isee)
