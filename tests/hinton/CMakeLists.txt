# hinton network core, file formats and CLI. The CLI tests run the built `hinton` binary.
isee_add_test(test_hinton LABELS hinton
  SOURCES
    step_test.cpp
    random_step_test.cpp
    validate_test.cpp
    binding_test.cpp
    net_json_test.cpp
    net_dot_test.cpp
    inputs_csv_test.cpp
    cli_test.cpp
    cpg_test.cpp
    malloc_counter.cpp
  LIBS hinton_io hinton_core isee_common isee_rng)
add_dependencies(test_hinton hinton)
