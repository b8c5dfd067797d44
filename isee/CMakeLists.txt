# isee: the user-facing command (run, resume, stats) and the local farm launcher.
add_executable(isee main.cpp cli/run_cmd.cpp cli/stats_cmd.cpp cli/control_cmd.cpp launch/supervisor.cpp)
target_include_directories(isee PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(isee PRIVATE evosun_run hinton_sim yars_load isee_common isee_proto cppzmq PkgConfig::ZMQ)
# The launcher starts its siblings: build them with it.
add_dependencies(isee evosun hinton yars)
