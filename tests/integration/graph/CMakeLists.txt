# The real service graph (deploy/gnc-launch + default.json) driven by gnc-ground --json: Python only, one ctest per
# case, each on its own DDS domain (see DOMAINS in test_graph.py), so the cases may run in parallel. PROCESSORS
# tells ctest -j that each one keeps about two cores busy (a lockstep graph runs as fast as it can).
foreach(case eigenaxis frozen_sun_alarm malformed thermal_restart opm optimal_reject_abort tcopm)
  add_test(NAME graph.${case}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_graph.py ${case}
                   --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
  set_tests_properties(graph.${case} PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
endforeach()
# OPM: waits for the next orbit noon (93 min of sim time) and flies 93 min, plus the solves (see WATCHDOG_OVERRIDE_S)
set_tests_properties(graph.opm PROPERTIES TIMEOUT 450)
# TCOPM at beta -75: waits one orbit + 25 min of sim time for its start and flies 93 min (see WATCHDOG_OVERRIDE_S)
set_tests_properties(graph.tcopm PROPERTIES TIMEOUT 900)
