# evosun: the evolution server. evosun_core = ENS3 and co-evolution as pure code (no I/O, no
# clock, no logging): standard library + isee_rng + the NetSpec genome of hinton, and pagmo2 for
# CMA-ES.
add_library(evosun_core STATIC
  core/blueprint.cpp
  core/cmaes_population.cpp
  core/cmaes_search.cpp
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
# The genome is hinton's NetSpec (hinton/core/net_spec.hpp, a plain struct).
target_link_libraries(evosun_core PUBLIC isee_rng hinton_core)
# CMA-ES (algorithm: cmaes, isee tune) is pagmo2's; its state is kept as text (boost and JSON).
target_link_libraries(evosun_core PRIVATE Pagmo::pagmo nlohmann_json::nlohmann_json)

# Adapters around the core: experiment files, the run database, in-process runs, the farm server.
add_subdirectory(config)
add_subdirectory(store)
add_subdirectory(run)
add_subdirectory(wire)

# The evosun executable (the server daemon).
add_executable(evosun main.cpp)
target_link_libraries(evosun PRIVATE evosun_wire evosun_run isee_common)
