# isee: the user-facing command (run, resume, stats) and the local farm launcher.
add_executable(isee main.cpp cli/run_cmd.cpp cli/stats_cmd.cpp cli/control_cmd.cpp cli/speed_cmd.cpp cli/course.cpp cli/fft_cmd.cpp cli/export_cmd.cpp cli/simplify_cmd.cpp cli/plot_cmd.cpp cli/best_cmd.cpp cli/gait_cmd.cpp cli/keygen_cmd.cpp cli/replay_cmd.cpp cli/report_cmd.cpp cli/dashboard_cmd.cpp cli/gait_run.cpp cli/best_controller.cpp cli/replicate.cpp cli/replicate_cmd.cpp cli/seed_runs.cpp cli/solve.cpp cli/solve_cmd.cpp cli/robust_cmd.cpp cli/speed_map.cpp cli/tune_cmd.cpp cli/tune_objective.cpp)
target_include_directories(isee PRIVATE ${CMAKE_SOURCE_DIR})
# Starting the farm's processes on this machine (isee run, isee tune), a library for its tests.
add_library(isee_launch STATIC launch/supervisor.cpp launch/local_workers.cpp)
target_include_directories(isee_launch PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_launch PUBLIC hinton_wire isee_common)
target_link_libraries(isee PRIVATE isee_launch evosun_run evosun_wire hinton_sim yars_load isee_common isee_transport isee_proto cppzmq PkgConfig::ZMQ)
# Analysis of walking behaviour (thesis chapter 4): pure functions over trajectories.
add_library(isee_analysis STATIC analysis/speed.cpp analysis/spectrum.cpp analysis/net_params.cpp analysis/export_c.cpp analysis/simplify.cpp analysis/svg_plot.cpp analysis/gait_check.cpp analysis/net_size.cpp analysis/spread.cpp analysis/robustness.cpp analysis/svg_heat_map.cpp)
target_include_directories(isee_analysis PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_analysis PUBLIC PkgConfig::KISSFFT hinton_core isee_common)
target_link_libraries(isee PRIVATE isee_analysis)

# The launcher starts its siblings: build them with it.
add_dependencies(isee evosun hinton yars)

# Pages for a person to look at (isee replay, report, dashboard): the data of a replay, HTML
# templates and scripts from isee/view/assets compiled in, the libraries inlined from Debian.
set(ISEE_VIEW_ASSETS page.html viewer.css errors.js replay.js report.css report.js dashboard.js)
list(TRANSFORM ISEE_VIEW_ASSETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/view/assets/ OUTPUT_VARIABLE asset_paths)
list(JOIN ISEE_VIEW_ASSETS "," asset_names)  # a ;-list would be split by the shell
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DASSET_DIR=${CMAKE_CURRENT_SOURCE_DIR}/view/assets -DASSETS=${asset_names}
          -DOUT_CPP=${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/view/embed_assets.cmake
  DEPENDS ${asset_paths} ${CMAKE_CURRENT_SOURCE_DIR}/view/embed_assets.cmake
  COMMENT "Embedding isee/view/assets")
add_library(isee_view STATIC view/recording.cpp view/replay_data.cpp view/page.cpp view/run_history.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp)
target_include_directories(isee_view PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_view PUBLIC hinton_sim yars_load evosun_store nlohmann_json::nlohmann_json)
target_link_libraries(isee PRIVATE isee_view PkgConfig::HTTPLIB)
