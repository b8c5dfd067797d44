# bench_yars_physics: yars Episode::step vs a minimal raw-ODE loop of the same model, side by side.
add_executable(bench_yars_physics physics_bench.cpp raw_ode_loop.cpp)
target_include_directories(bench_yars_physics PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(bench_yars_physics PRIVATE yars_load yars_core)
add_dependencies(bench bench_yars_physics)
