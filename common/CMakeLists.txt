# isee_common: what every executable shares (version, logging set-up, data and sibling paths).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/common/version.hpp @ONLY)
add_library(isee_common STATIC app.cpp host_steal.cpp paths.cpp stop_signal.cpp)
target_include_directories(isee_common PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
target_compile_definitions(isee_common PRIVATE ISEE_DATA_DIR_DEFAULT="${ISEE_DATA_DIR}")
target_link_libraries(isee_common PUBLIC spdlog::spdlog CLI11::CLI11)

# isee_rng: header-only deterministic random streams, safe for the no-I/O cores.
add_library(isee_rng INTERFACE)
target_include_directories(isee_rng INTERFACE ${CMAKE_SOURCE_DIR})

# isee_security: CURVE key files, allowlists and the ZAP handler every secured socket shares.
add_library(isee_security STATIC curve_keys.cpp curve_guard.cpp)
target_include_directories(isee_security PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_security PUBLIC isee_common cppzmq PkgConfig::ZMQ spdlog::spdlog Threads::Threads)

# isee_transport: the ZeroMQ poll and the server and client socket builders every daemon shares.
add_library(isee_transport STATIC transport.cpp)
target_include_directories(isee_transport PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_transport PUBLIC isee_security)

# isee_episode: the settings of a simulated episode and their one validation (no I/O; used by
# hinton, yars and evosun alike).
add_library(isee_episode STATIC episode_settings.cpp)
target_include_directories(isee_episode PUBLIC ${CMAKE_SOURCE_DIR})
