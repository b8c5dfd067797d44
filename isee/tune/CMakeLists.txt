# Tuning a controller's named parameters by CMA-ES (pagmo2, Debian's libpagmo-dev): the search
# and its resumable state, no I/O.
add_library(isee_tune STATIC cmaes_search.cpp)
target_include_directories(isee_tune PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isee_tune PUBLIC isee_common PRIVATE Pagmo::pagmo nlohmann_json::nlohmann_json)
