# farm_conformance: the isee.farm/1 conformance cases (both directions) and their runner;
# farm-conformance: its CLI. Shares levels, outcomes and report formats with sim_conformance.
add_library(farm_conformance STATIC messages.cpp worker_link.cpp ledger_probe.cpp server_context.cpp server_cases.cpp
                                    child_process.cpp worker_context.cpp worker_cases.cpp runner.cpp)
target_link_libraries(farm_conformance PUBLIC sim_conformance isee_proto isee_common cppzmq PkgConfig::ZMQ spdlog::spdlog)

add_executable(farm-conformance main.cpp)
target_link_libraries(farm-conformance PRIVATE farm_conformance hinton_io)
