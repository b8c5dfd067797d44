# isee_proto: C++ code generated from the protocol schemas (the only schemas of the project).
set(ISEE_PROTO_FILES network.proto sim.proto farm.proto run.proto)
set(generated_srcs)
set(generated_hdrs)
foreach(proto ${ISEE_PROTO_FILES})
  get_filename_component(stem ${proto} NAME_WE)
  set(out_cc ${CMAKE_CURRENT_BINARY_DIR}/proto/${stem}.pb.cc)
  set(out_h ${CMAKE_CURRENT_BINARY_DIR}/proto/${stem}.pb.h)
  add_custom_command(
    OUTPUT ${out_cc} ${out_h}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/proto
    COMMAND protobuf::protoc --cpp_out=${CMAKE_CURRENT_BINARY_DIR}/proto
            -I ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${proto} protobuf::protoc
    COMMENT "protoc ${proto}")
  list(APPEND generated_srcs ${out_cc})
  list(APPEND generated_hdrs ${out_h})
endforeach()
add_library(isee_proto STATIC ${generated_srcs} ${generated_hdrs})
# Generated code is not ours to lint.
target_compile_options(isee_proto PRIVATE -w)
target_include_directories(isee_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(isee_proto PUBLIC protobuf::libprotobuf)
target_link_libraries(isee_proto PUBLIC isee_episode)
