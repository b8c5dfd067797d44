# evosun_wire: the server side of isee.farm (task ledger over a ZeroMQ ROUTER).
add_library(evosun_wire STATIC farm_evaluator.cpp run_control.cpp control_client.cpp)
target_include_directories(evosun_wire PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(evosun_wire PUBLIC evosun_run hinton_wire isee_transport cppzmq PkgConfig::ZMQ spdlog::spdlog)
