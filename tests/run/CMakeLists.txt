# Running experiments: YAML experiment files, the checkpoint codec, the run database, the
# generation loop with resume, and `isee run/resume/stats` end to end (test_run_slow: the
# multi-run CLI determinism checks on the real Aibo).
isee_add_test(test_run LABELS "evosun;run"
  SOURCES experiment_test.cpp docs_test.cpp checkpoint_test.cpp run_store_test.cpp run_loop_test.cpp task_ledger_test.cpp port_wiring_test.cpp cli_test.cpp best_test.cpp solve_test.cpp
  LIBS evosun_run evosun_store evosun_config hinton_sim)
isee_add_test(test_run_slow LABELS "evosun;run;slow" SOURCES cli_slow_test.cpp experiments_smoke_test.cpp
  LIBS evosun_run evosun_store evosun_config hinton_sim)
# The CLI tests run the built binary.
add_dependencies(test_run isee hinton evosun yars)
add_dependencies(test_run_slow isee)
