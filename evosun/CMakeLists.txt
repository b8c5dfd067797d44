# evosun: the evolution server. evosun_core = ENS3 and co-evolution as pure code (no I/O, no
# clock, no logging): standard library + isee_rng + the NetSpec genome of hinton.
add_library(evosun_core STATIC
  core/blueprint.cpp
  core/ens3_params.cpp
  core/evaluator.cpp
  core/evolution.cpp
  core/evolution_config.cpp
  core/genome.cpp
  core/pairing.cpp
  core/parameter_mutation.cpp
  core/reproduction.cpp
  core/selection.cpp
  core/structure_mutation.cpp
  core/variation.cpp)
target_include_directories(evosun_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(evosun_core PUBLIC isee_rng)
# Only hinton/core/net_spec.hpp (a plain struct header) is used; link hinton_core when it exists
# so consumers of evosun_core get one consistent hinton.
if(TARGET hinton_core)
  target_link_libraries(evosun_core PUBLIC hinton_core)
endif()

