cmake_minimum_required(VERSION 3.25)
project(isee VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Evolutionary robotics farm: evosun (ENS3), hinton (evaluator), yars (ODE simulator)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in <build>/bin so daemons find their siblings next to themselves.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Data files (robots, start networks, experiments) are looked up under this directory unless the
# ISEE_DATA_DIR environment variable overrides it (see common/paths.hpp).
set(ISEE_DATA_DIR "${CMAKE_SOURCE_DIR}" CACHE PATH "Directory holding yars/robots, examples, experiments")

add_compile_options(-Wall -Wextra -Wpedantic)

# --- Dependencies: Debian 12 packages only (scripts/install-deps) -------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(cppzmq REQUIRED)
find_package(Protobuf REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pagmo REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(KISSFFT REQUIRED IMPORTED_TARGET kissfft-float)
find_package(Threads REQUIRED)

enable_testing()

# Libraries first, then the programs on them; each daemon's directory builds its own executable.
# Targets may be linked before the directory defining them is read (CMake resolves names at
# generation), so the order below is only for reading.
add_subdirectory(common)
add_subdirectory(proto)
add_subdirectory(hinton)
add_subdirectory(yars)
add_subdirectory(evosun)
add_subdirectory(isee)
add_subdirectory(conformance)
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(fuzz)

