# Benchmarks: separate programs (never tests) that print ratios measured side by side in one run.
# Each area adds bench/<area>/CMakeLists.txt; `cmake --build build --target bench` builds them all.
add_custom_target(bench)
file(GLOB areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${areas})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
