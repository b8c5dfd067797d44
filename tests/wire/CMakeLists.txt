isee_add_test(test_wire LABELS "wire;yars"
  SOURCES sim_service_test.cpp sim_server_test.cpp reset_effects_test.cpp pipelining_test.cpp older_simulator_test.cpp
  LIBS yars_wire hinton_sim hinton_io)
