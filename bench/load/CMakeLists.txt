add_executable(farm-load farm_load.cpp)
target_include_directories(farm-load PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(farm-load PRIVATE evosun_wire hinton_wire Threads::Threads)
add_dependencies(bench farm-load)
# A smoke run so the program does not rot (the real load test is 200 workers for 60 s, by hand).
add_test(NAME "bench: farm-load smoke (10 workers, 2 s)" COMMAND farm-load --workers 10 --seconds 2)
set_tests_properties("bench: farm-load smoke (10 workers, 2 s)" PROPERTIES LABELS farm TIMEOUT 60)
