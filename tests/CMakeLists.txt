# Test executables, one per area (tests/<area>/CMakeLists.txt). Each Catch2 test case becomes its
# own ctest entry (catch_discover_tests), labelled by area; slow integration tests are labelled
# "slow" so `ctest -LE slow` skips them.

include(Catch)
add_library(isee_catch_main OBJECT main.cpp)
target_link_libraries(isee_catch_main PUBLIC Catch2::Catch2)

# isee_add_test(<name> LABELS <labels...> [TIMEOUT seconds] SOURCES <files...> LIBS <targets...>)
# Every test case gets the TIMEOUT (default 300 s, 900 s for "slow"), so a hang fails with its
# name instead of eating CI's time.
function(isee_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:isee_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ISEE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ISEE_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    ISEE_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # --warn NoTests: a ctest entry whose name matches no test case fails instead of passing vacuously
  # (test names must not contain ";", which CMake splits on).
  # catch_discover_tests passes properties through a script that keeps only the first label of a
  # list, so every test gets one label: "slow" for the slow executables (run them apart with
  # `ctest -L slow`, skip them with `ctest -LE slow`), else its area.
  list(GET T_LABELS 0 labels)
  if("slow" IN_LIST T_LABELS)
    set(labels slow)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
    if("slow" IN_LIST T_LABELS)
      set(T_TIMEOUT 900)
    endif()
  endif()
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT} TEST_PREFIX "${name}: "
                       DISCOVERY_TIMEOUT 30)
endfunction()

foreach(area analysis browser cli common conformance deploy eval evosun farm format hinton partition rules run security settings tune view wire yars)
  add_subdirectory(${area})
endforeach()
