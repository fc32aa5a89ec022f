# The operator console in headless Chromium (test_console.py): the default graph, a frozen-sun pitch commanded from
# the page, its alarm acknowledged there (~3 min wall). Screenshots go to test-artifacts/console in the build tree.
add_test(NAME console.browser_frozen_sun
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_console.py browser_frozen_sun
                 --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR}
                 --artifacts ${CMAKE_BINARY_DIR}/test-artifacts/console)
set_tests_properties(console.browser_frozen_sun PROPERTIES LABELS integration TIMEOUT 450 PROCESSORS 2)
