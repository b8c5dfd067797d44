# The tree is formatted as .clang-format says (scripts/check-format; clang-format from Debian 12).
add_test(NAME "format: every C++ file of the tree follows .clang-format"
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format ${CMAKE_SOURCE_DIR})
set_tests_properties("format: every C++ file of the tree follows .clang-format" PROPERTIES LABELS format TIMEOUT 300)
