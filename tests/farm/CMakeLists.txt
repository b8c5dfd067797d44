isee_add_test(test_farm LABELS "farm;evosun;hinton" SOURCES farm_test.cpp protocol_test.cpp control_test.cpp robustness_test.cpp worker_test.cpp LIBS evosun_wire hinton_wire)
isee_add_test(test_farm_slow LABELS "farm;slow" SOURCES launcher_test.cpp LIBS evosun_store)
# scripts/chaos in its short mode: a farm run of 3 workers while processes (workers, simulators,
# evosun) are killed every 1.5 s, resumed when evosun was the victim; it must end with the
# statistics of an undisturbed run and an intact run.db.
add_test(NAME "chaos: a farm run survives SIGKILLs of workers, simulators and evosun with identical statistics"
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/chaos --short --bin-dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties("chaos: a farm run survives SIGKILLs of workers, simulators and evosun with identical statistics"
                     PROPERTIES LABELS slow TIMEOUT 900)
# The same across two hosts (network namespaces): far workers too, and cuts of the link to them.
# Needs root, ip and unshare; without them it exits 77, which ctest reports as skipped.
add_test(NAME "chaos: a farm across two hosts survives kills and network cuts with identical statistics"
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/chaos --short --cut-network --bin-dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties("chaos: a farm across two hosts survives kills and network cuts with identical statistics"
                     PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 900)
