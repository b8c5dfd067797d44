add_executable(bench_farm bench_farm.cpp)
target_link_libraries(bench_farm PRIVATE evosun_wire evosun_config hinton_sim hinton_wire yars_wire yars_load)
add_dependencies(bench bench_farm)
