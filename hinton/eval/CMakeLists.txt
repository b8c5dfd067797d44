# hinton_eval: the closed loop and fitness terms (core: no I/O, no sockets, no clock).
add_library(hinton_eval STATIC fitness.cpp evaluate.cpp evaluate_lanes.cpp prepare_tasks.cpp step_episodes.cpp combine_trials.cpp
                        gait_settings.cpp)
target_include_directories(hinton_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hinton_eval PUBLIC hinton_core isee_episode Threads::Threads)
