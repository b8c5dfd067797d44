# evosun_run: running an experiment in this process (inline evaluation) with its run database.
add_library(evosun_run STATIC inline_evaluator.cpp run_evaluator.cpp run_loop.cpp session.cpp task_ledger.cpp)
target_include_directories(evosun_run PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(evosun_run PUBLIC evosun_core evosun_config evosun_store hinton_eval)
