# Rules the build enforces on the tree's structure.
add_test(NAME "rules: no file under */core/ includes ZeroMQ, protobuf, SQLite, spdlog or CLI11"
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-core-includes ${CMAKE_SOURCE_DIR})
set_tests_properties("rules: no file under */core/ includes ZeroMQ, protobuf, SQLite, spdlog or CLI11"
                     PROPERTIES LABELS rules TIMEOUT 60)
# The check itself catches a violation (a core that includes ZeroMQ), so it cannot pass vacuously.
add_test(NAME "rules: the core-include check refuses a core that includes ZeroMQ"
         COMMAND sh -c "d=$(mktemp -d) && mkdir -p $d/evosun/core $d/hinton/core $d/yars/core $d/hinton/eval $d/common && touch $d/common/episode_settings.hpp $d/common/episode_settings.cpp && printf '#include <zmq.hpp>\\n' > $d/yars/core/bad.cpp && ! ${CMAKE_SOURCE_DIR}/scripts/check-core-includes $d; r=$?; rm -rf $d; exit $r")
set_tests_properties("rules: the core-include check refuses a core that includes ZeroMQ" PROPERTIES LABELS rules TIMEOUT 60)
add_test(NAME "rules: every ctest entry has its own TIMEOUT"
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check-test-timeouts ${CMAKE_BINARY_DIR})
set_tests_properties("rules: every ctest entry has its own TIMEOUT" PROPERTIES LABELS rules TIMEOUT 120)
add_test(NAME "rules: each daemon builds its own executable, no if(TARGET) or if(EXISTS) scaffolding"
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-cmake-layout ${CMAKE_SOURCE_DIR})
set_tests_properties("rules: each daemon builds its own executable, no if(TARGET) or if(EXISTS) scaffolding"
                     PROPERTIES LABELS rules TIMEOUT 60)
# ... and it catches scaffolding and a daemon built elsewhere, so it cannot pass vacuously.
add_test(NAME "rules: the layout check refuses scaffolding and a daemon built elsewhere"
         COMMAND sh -c "d=$(mktemp -d) && for x in evosun hinton yars isee; do mkdir -p $d/$x && echo \"add_executable($x main.cpp)\" > $d/$x/CMakeLists.txt; done && ${CMAKE_SOURCE_DIR}/scripts/check-cmake-layout $d && printf 'if(TARGET foo)\\nendif()\\n' >> $d/yars/CMakeLists.txt && ! ${CMAKE_SOURCE_DIR}/scripts/check-cmake-layout $d && echo 'add_executable(other main.cpp)' > $d/yars/CMakeLists.txt && ! ${CMAKE_SOURCE_DIR}/scripts/check-cmake-layout $d; r=$?; rm -rf $d; exit $r")
set_tests_properties("rules: the layout check refuses scaffolding and a daemon built elsewhere"
                     PROPERTIES LABELS rules TIMEOUT 60)
# scripts/stress-test reports a test that fails under load by name, run by run, and stops its load
# (its own: when the suite itself runs under scripts/stress-test, the outer load stays).
add_test(NAME "rules: stress-test names every failing test of every run and stops its load"
         COMMAND sh -c "before=$(pgrep stress-ng | sort); d=$(mktemp -d) && printf 'add_test(fine true)\\nadd_test(fails-under-load false)\\n' > $d/CTestTestfile.cmake && out=$(ISEE_BUILD_DIR=$d ${CMAKE_SOURCE_DIR}/scripts/stress-test 2); r=$?; echo \"$out\"; rm -rf $d; [ $r -eq 1 ] && echo \"$out\" | grep -q 'run 1: 2 - fails-under-load' && echo \"$out\" | grep -q 'run 2: 2 - fails-under-load' && echo \"$out\" | grep -q '2 of 2 run(s) had failures' && [ \"$(pgrep stress-ng | sort)\" = \"$before\" ]")
set_tests_properties("rules: stress-test names every failing test of every run and stops its load"
                     PROPERTIES LABELS rules TIMEOUT 120)
# CMake splits a test's name on ";": a Catch2 test case named with one becomes two ctest entries
# that match no test (and fail with --warn NoTests, less clearly than this).
add_test(NAME "rules: no Catch2 test case name holds a semicolon"
         COMMAND sh -c "! grep -rnE 'TEST_CASE\\(\"[^\"]*;' ${CMAKE_SOURCE_DIR}/tests")
set_tests_properties("rules: no Catch2 test case name holds a semicolon" PROPERTIES LABELS rules TIMEOUT 60)
