# bench_net_step: ns per hinton::step, dense vs sparse weights, at the sizes the farm runs.
add_executable(bench_net_step bench_net_step.cpp)
target_include_directories(bench_net_step PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(bench_net_step PRIVATE hinton_core isee_rng)
add_dependencies(bench bench_net_step)
