# hinton_local_sim: yars in this process (LocalSimPort), no ZeroMQ: what `isee run --inline` uses.
add_library(hinton_local_sim STATIC local_sim_port.cpp)
target_include_directories(hinton_local_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hinton_local_sim PUBLIC hinton_eval yars_core)

# hinton_sim: both SimPort adapters, the remote one speaking isee.sim over ZeroMQ (RemoteSimPort).
add_library(hinton_sim STATIC remote_sim_port.cpp)
target_include_directories(hinton_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hinton_sim PUBLIC hinton_local_sim hinton_eval hinton_wire yars_wire)
