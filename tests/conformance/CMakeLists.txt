# test_conformance: the conformance runner (unit level, against fake peers) and yars-conformance
# run against `yars serve`, the Python example simulator and deliberately broken peers.
# The Python simulator's protobuf module, generated into the build dir (never committed).
set(pb2_dir ${CMAKE_CURRENT_BINARY_DIR}/python)
add_custom_command(
  OUTPUT ${pb2_dir}/sim_pb2.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${pb2_dir}
  COMMAND protobuf::protoc --python_out=${pb2_dir} -I ${CMAKE_SOURCE_DIR}/proto ${CMAKE_SOURCE_DIR}/proto/sim.proto
  DEPENDS ${CMAKE_SOURCE_DIR}/proto/sim.proto protobuf::protoc
  COMMENT "protoc --python_out sim.proto (examples/python_sim)")
add_custom_target(conformance_python_pb2 DEPENDS ${pb2_dir}/sim_pb2.py)

isee_add_test(test_conformance LABELS "conformance"
  SOURCES runner_test.cpp peers_test.cpp
  LIBS sim_conformance Threads::Threads)
target_compile_definitions(test_conformance PRIVATE CONFORMANCE_PB2_DIR="${pb2_dir}")
add_dependencies(test_conformance conformance_python_pb2 yars-conformance yars)

# farm-conformance against broken peers (fast), and its whole suite against evosun and against
# hinton worker + yars serve (up to ~10 s each on a loaded machine: "slow").
isee_add_test(test_farm_conformance LABELS "conformance"
  SOURCES farm_test.cpp
  LIBS farm_conformance Threads::Threads)
add_dependencies(test_farm_conformance farm-conformance)
isee_add_test(test_farm_conformance_slow LABELS "conformance;slow"
  SOURCES farm_suites_test.cpp
  LIBS farm_conformance)
add_dependencies(test_farm_conformance_slow farm-conformance evosun hinton yars)
