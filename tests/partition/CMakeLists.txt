# The network-partition test: a worker on another "host" (a network namespace joined to evosun's by
# a veth pair) is cut off mid-generation and healed. It needs root (CAP_NET_ADMIN), `ip` and
# `unshare`; without them it exits 77, which ctest reports as skipped (SKIP_RETURN_CODE), since
# Catch2 v2 cannot skip. Slow (real physics, two runs): label "slow".
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME "partition: a cut-off worker is declared dead, its tasks reissued, its late results dropped, it rejoins"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/partition_test.py
                   --bin-dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --source-dir ${CMAKE_SOURCE_DIR})
  set_tests_properties("partition: a cut-off worker is declared dead, its tasks reissued, its late results dropped, it rejoins"
                       PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 240)
endif()
