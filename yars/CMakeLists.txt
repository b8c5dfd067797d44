# yars: the ODE simulator of the Aibo ERS-7 (and any URDF robot).
#   yars_core  physics (no I/O): RobotModel, Episode (ODE bodies or the cart-pole), describe, sine gait   -> std, Eigen, ODE, isee_rng, isee_episode
#   yars_load  robot files: URDF (urdfdom) + YAML side file -> RobotModel
#   yars_cli   `yars describe`, `yars episode`
#   yars       thin main
add_library(yars_core STATIC
  core/robot_model.cpp core/robot_description.cpp core/ode_thread.cpp core/ode_world.cpp
  core/build_world.cpp core/actuate.cpp core/collide.cpp core/sense.cpp core/episode.cpp
  core/sine_gait.cpp core/episode_settings.cpp core/thread_pool.cpp core/cart_pole.cpp core/cart_pole_episode.cpp)
target_include_directories(yars_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(yars_core PUBLIC PkgConfig::ODE Eigen3::Eigen isee_rng isee_episode Threads::Threads)

add_library(yars_load STATIC load/side_file.cpp load/urdf_model.cpp load/robot_loader.cpp load/cart_pole_model.cpp)
target_include_directories(yars_load PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(yars_load PUBLIC yars_core isee_common PRIVATE urdfdom::urdfdom_model yaml-cpp)

add_library(yars_cli STATIC cli/describe_command.cpp cli/episode_command.cpp cli/episode_csv.cpp)
target_include_directories(yars_cli PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(yars_cli PUBLIC yars_load yars_core isee_common)

# The isee.sim service (yars serve) and its client library.
add_subdirectory(wire)

add_executable(yars main.cpp)
target_link_libraries(yars PRIVATE yars_cli yars_wire)
