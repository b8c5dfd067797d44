# evosun_config: experiment files (YAML) -> EvolutionConfig + evaluation spec.
add_library(evosun_config STATIC experiment_yaml.cpp)
target_include_directories(evosun_config PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(evosun_config PUBLIC evosun_core hinton_eval hinton_io isee_common yaml-cpp)
