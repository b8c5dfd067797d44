# Pages in a real browser: headless Chromium with software WebGL, driven by Selenium (Debian:
# chromium, chromium-driver, python3-selenium; scripts/install-deps installs them). Label
# "browser"; `ctest -L browser` runs just these. Debian's selenium is only on /usr/bin/python3.
# `scripts/doc-screenshots` runs them with --shots docs/ to refresh the pictures in docs/viewing.md.
foreach(page replay report dashboard)
  set(test_name "browser: ${page} page in headless Chromium")
  add_test(NAME "${test_name}"
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${page}_test.py
                   --bin-dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --source-dir ${CMAKE_SOURCE_DIR})
  set_tests_properties("${test_name}" PROPERTIES LABELS browser TIMEOUT 600)
endforeach()
