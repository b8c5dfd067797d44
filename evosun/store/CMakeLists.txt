# evosun_store: the run database (SQLite) and the checkpoint codec (proto/run.proto).
add_library(evosun_store STATIC sqlite.cpp checkpoint.cpp run_store.cpp)
target_include_directories(evosun_store PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(evosun_store PUBLIC evosun_core hinton_io isee_proto isee_common SQLite::SQLite3)
