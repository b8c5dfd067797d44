# hinton_sim: SimPort adapters: yars in process (LocalSimPort) and isee.sim over ZeroMQ (RemoteSimPort).
add_library(hinton_sim STATIC local_sim_port.cpp remote_sim_port.cpp)
target_include_directories(hinton_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hinton_sim PUBLIC hinton_eval hinton_wire yars_core yars_wire)

# `hinton eval` lives here because it needs the simulator adapters; it joins the hinton executable.
target_sources(hinton PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/eval_cmd.cpp)
target_link_libraries(hinton PRIVATE hinton_sim yars_load)
