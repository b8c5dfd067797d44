# yars_wire: the isee.sim protocol over ZeroMQ (service, server loop, client library, serve command).
add_library(yars_wire STATIC codec.cpp sim_service.cpp sim_admit.cpp sim_execute.cpp sim_server.cpp sim_client.cpp
                             serve_cmd.cpp)
target_include_directories(yars_wire PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(yars_wire PUBLIC yars_core yars_load isee_proto isee_common isee_transport cppzmq PkgConfig::ZMQ
                      Threads::Threads)
