# isee: the user-facing command (run, resume, stats).
add_executable(isee main.cpp cli/run_cmd.cpp cli/stats_cmd.cpp)
target_include_directories(isee PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(isee PRIVATE evosun_run hinton_sim yars_load isee_common)
