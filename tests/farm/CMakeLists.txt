isee_add_test(test_farm LABELS "farm;evosun;hinton" SOURCES farm_test.cpp protocol_test.cpp control_test.cpp robustness_test.cpp LIBS evosun_wire hinton_wire)
isee_add_test(test_farm_slow LABELS "farm;slow" SOURCES launcher_test.cpp LIBS evosun_store)
