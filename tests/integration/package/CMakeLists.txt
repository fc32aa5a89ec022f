# The installable product (test_package.py): the .deb cpack builds (the fixture), unpacked under a temporary prefix
# and run from there, and installed on this machine with dpkg (root) and purged again. One private domain per case.
set(args --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
add_test(NAME package.deb COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_package.py deb ${args})
set_tests_properties(package.deb PROPERTIES LABELS integration TIMEOUT 300 FIXTURES_SETUP gnc_deb)
foreach(case relocated installed)
  add_test(NAME package.${case} COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_package.py ${case} ${args})
  # Each flies a lockstep graph, which keeps about two cores busy.
  set_tests_properties(package.${case} PROPERTIES LABELS integration TIMEOUT 450 FIXTURES_REQUIRED gnc_deb
                       SKIP_RETURN_CODE 77 PROCESSORS 2)
endforeach()
# The services' sd_notify side of the units (READY, the watchdog, STOPPING), with the test as systemd.
add_test(NAME package.watchdog COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_watchdog.py
                                       --bin-dir $<TARGET_FILE_DIR:gnc-ground> --domain 117)
set_tests_properties(package.watchdog PROPERTIES LABELS integration TIMEOUT 120)
