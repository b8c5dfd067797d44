# isee: the user-facing command (run, resume, stats) and the local farm launcher.
add_executable(isee main.cpp cli/run_cmd.cpp cli/stats_cmd.cpp cli/control_cmd.cpp cli/speed_cmd.cpp cli/course.cpp cli/fft_cmd.cpp cli/export_cmd.cpp cli/simplify_cmd.cpp cli/plot_cmd.cpp cli/best_cmd.cpp cli/gait_cmd.cpp cli/keygen_cmd.cpp launch/supervisor.cpp)
target_include_directories(isee PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(isee PRIVATE evosun_run hinton_sim yars_load isee_common isee_security isee_proto cppzmq PkgConfig::ZMQ)
# Analysis of walking behaviour (thesis chapter 4): pure functions over trajectories.
add_library(isee_analysis STATIC analysis/speed.cpp analysis/spectrum.cpp analysis/net_params.cpp analysis/export_c.cpp analysis/simplify.cpp analysis/svg_plot.cpp analysis/gait_check.cpp)
target_include_directories(isee_analysis PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_analysis PUBLIC PkgConfig::KISSFFT hinton_core)
target_link_libraries(isee PRIVATE isee_analysis)

# The launcher starts its siblings: build them with it.
add_dependencies(isee evosun hinton yars)
