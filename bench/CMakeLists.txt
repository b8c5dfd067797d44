# Benchmarks: separate programs (never tests) that print ratios measured side by side in one run.
# Each area adds bench/<area>/CMakeLists.txt; `cmake --build build --target bench` builds them all.
add_custom_target(bench)
foreach(area farm hinton load wire yars)
  add_subdirectory(${area})
endforeach()
