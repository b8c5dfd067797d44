# hinton_wire: the worker side of isee.farm (codec and worker loop).
add_library(hinton_wire STATIC eval_codec.cpp farm_worker.cpp server_frame.cpp)
target_include_directories(hinton_wire PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hinton_wire PUBLIC hinton_eval hinton_io isee_proto isee_transport cppzmq PkgConfig::ZMQ spdlog::spdlog)
