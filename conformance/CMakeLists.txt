# sim_conformance: the isee.sim/1 conformance cases and their runner; yars-conformance: its CLI.
add_library(sim_conformance STATIC case.cpp connection.cpp description_check.cpp observation_check.cpp
                                   cases_handshake.cpp cases_episode.cpp cases_errors.cpp cases_properties.cpp
                                   runner.cpp)
target_include_directories(sim_conformance PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sim_conformance PUBLIC isee_proto isee_common isee_transport cppzmq PkgConfig::ZMQ spdlog::spdlog)

add_executable(yars-conformance main.cpp)
target_link_libraries(yars-conformance PRIVATE sim_conformance)

add_subdirectory(farm)
