# hinton: the network runtime (core), its file/wire formats (io) and the `hinton` command.
file(GLOB hinton_core_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(hinton_core STATIC ${hinton_core_srcs})
target_include_directories(hinton_core PUBLIC ${CMAKE_SOURCE_DIR})
# The core links only the standard library and Eigen (docs/network.md, style.md 5.1).
target_link_libraries(hinton_core PUBLIC Eigen3::Eigen)

file(GLOB hinton_io_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(hinton_io STATIC ${hinton_io_srcs})
target_link_libraries(hinton_io PUBLIC hinton_core isee_proto isee_common)

add_subdirectory(eval)
add_subdirectory(sim)
add_subdirectory(wire)

# The hinton executable: one hinton/cli/<command>.cpp each, `hinton eval` (needs the simulator
# adapters) and `hinton worker` (the farm worker), registered in main.cpp.
file(GLOB hinton_cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(hinton main.cpp ${hinton_cli_srcs} sim/eval_cmd.cpp wire/worker_cmd.cpp)
target_link_libraries(hinton PRIVATE hinton_io hinton_core hinton_sim hinton_wire yars_load isee_common)
