# yars: physics core, robot files, CLI. test_yars runs in seconds; test_yars_slow holds the
# multi-seed robustness/convergence sweep (label "slow").
isee_add_test(test_yars LABELS yars
  SOURCES robot_model_test.cpp loader_test.cpp episode_test.cpp contact_noise_test.cpp
          determinism_test.cpp environment_test.cpp gait_test.cpp cli_test.cpp view_support_test.cpp
          cart_pole_test.cpp
  LIBS yars_cli yars_load yars_core Threads::Threads)
add_dependencies(test_yars yars)  # the CLI and cross-process tests run the binary

isee_add_test(test_yars_slow LABELS yars slow
  SOURCES slow/robustness_test.cpp
  LIBS yars_load yars_core Threads::Threads)
