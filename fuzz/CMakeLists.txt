# Fuzz targets: one per entry point that parses bytes from a peer or a file (docs/fuzzing.md).
# Always: each target with the corpus-replay driver (replay_main.cpp), run by ctest over the
# committed seed corpus plus a fixed batch of mutations (label "fuzz").
# With -DISEE_FUZZ=ON and clang: libFuzzer binaries <target>_fuzzer, the whole tree instrumented
# with AddressSanitizer and UndefinedBehaviorSanitizer (`cmake --build B --target fuzzers`).
option(ISEE_FUZZ "Build libFuzzer targets (needs clang: CC=clang CXX=clang++)" OFF)

set(isee_fuzz_targets sim_service farm_server worker_frame control net_json experiment)
set(isee_fuzz_libs_sim_service yars_wire)
set(isee_fuzz_libs_farm_server evosun_wire hinton_wire)
set(isee_fuzz_libs_worker_frame hinton_wire)
set(isee_fuzz_libs_control evosun_wire)
set(isee_fuzz_libs_net_json hinton_io)
set(isee_fuzz_libs_experiment evosun_config)

set(isee_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# The tree's own files are seeds too (not copied into the corpus, so editing them breaks nothing).
set(isee_fuzz_extra_net_json ${CMAKE_SOURCE_DIR}/examples/networks ${CMAKE_SOURCE_DIR}/experiments/networks)
set(isee_fuzz_extra_experiment ${CMAKE_SOURCE_DIR}/experiments ${CMAKE_SOURCE_DIR}/deploy/config)
foreach(t ${isee_fuzz_targets})
  add_executable(${t}-replay ${t}_fuzz.cpp replay_main.cpp)
  target_include_directories(${t}-replay PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${t}-replay PRIVATE ${isee_fuzz_libs_${t}} spdlog::spdlog)
  set_target_properties(${t}-replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_test(NAME "fuzz: ${t} corpus and 2000 mutations"
           COMMAND ${t}-replay --mutations 2000 --seed 1 --save-crash ${CMAKE_BINARY_DIR}/fuzz ${isee_fuzz_corpus}/${t}
                   ${isee_fuzz_extra_${t}})
  set_tests_properties("fuzz: ${t} corpus and 2000 mutations" PROPERTIES LABELS fuzz TIMEOUT 60)
endforeach()

# The seed corpus generator (run it after changing a message: make_corpus fuzz/corpus).
add_executable(make_corpus make_corpus.cpp)
target_include_directories(make_corpus PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(make_corpus PRIVATE evosun_wire hinton_wire)
set_target_properties(make_corpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
# The corpus in the tree is what the generator writes.
add_test(NAME "fuzz: the committed corpus is what make_corpus writes"
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:make_corpus> -DCORPUS=${isee_fuzz_corpus}
                 -DSCRATCH=${CMAKE_BINARY_DIR}/fuzz/corpus-check -P ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.cmake)
set_tests_properties("fuzz: the committed corpus is what make_corpus writes" PROPERTIES LABELS fuzz TIMEOUT 60)

if(ISEE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ISEE_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # Instrument every target of the tree (coverage for libFuzzer, ASan + UBSan everywhere), so the
  # libraries the targets exercise report their bugs too.
  set(san address,undefined)
  function(isee_fuzz_instrument dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(tgt ${targets})
      get_target_property(type ${tgt} TYPE)
      if(type MATCHES "STATIC_LIBRARY|OBJECT_LIBRARY|EXECUTABLE|SHARED_LIBRARY")
        target_compile_options(${tgt} PRIVATE -fsanitize=fuzzer-no-link,${san} -fno-omit-frame-pointer -g)
        if(NOT type MATCHES "STATIC_LIBRARY|OBJECT_LIBRARY")
          target_link_options(${tgt} PRIVATE -fsanitize=${san})
        endif()
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(sub ${subdirs})
      isee_fuzz_instrument(${sub})
    endforeach()
  endfunction()
  isee_fuzz_instrument(${CMAKE_SOURCE_DIR})

  add_custom_target(fuzzers)
  foreach(t ${isee_fuzz_targets})
    add_executable(${t}_fuzzer ${t}_fuzz.cpp)
    target_include_directories(${t}_fuzzer PRIVATE ${CMAKE_SOURCE_DIR})
    target_compile_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,${san} -fno-omit-frame-pointer -g)
    target_link_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,${san})
    target_link_libraries(${t}_fuzzer PRIVATE ${isee_fuzz_libs_${t}} spdlog::spdlog)
    set_target_properties(${t}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(fuzzers ${t}_fuzzer)
  endforeach()
endif()
