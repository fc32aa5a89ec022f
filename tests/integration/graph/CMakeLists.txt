# The real service graph (deploy/gnc-launch + default.json) driven by gnc-ground --json: Python only, one ctest per
# case, each on its own DDS domain (see DOMAINS in test_graph.py), so the cases may run in parallel. PROCESSORS
# tells ctest -j that each one keeps about two cores busy (a lockstep graph runs as fast as it can).
foreach(case eigenaxis frozen_sun_alarm malformed thermal_restart opm optimal_reject_abort tcopm scenario_default)
  add_test(NAME graph.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_graph.py ${case}
                   --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
  set_tests_properties(graph.${case} PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
endforeach()
# eigenaxis: 93 min of flight, ~220 s wall on a loaded machine (see WATCHDOG_OVERRIDE_S)
set_tests_properties(graph.eigenaxis PROPERTIES TIMEOUT 450)
# OPM: the clock starts 45 min of sim before the second orbit noon; the solves, then 93 min of flight (WATCHDOG_OVERRIDE_S)
set_tests_properties(graph.opm PROPERTIES TIMEOUT 450)
# frozen-sun: the clock starts 20 min of sim before orbit noon, then ~20 min to the actual alarm and 40 min of flight
set_tests_properties(graph.frozen_sun_alarm PROPERTIES TIMEOUT 450)
# The main job's default scenario (deploy/scenarios/default.sh), start to summary
set_tests_properties(graph.scenario_default PROPERTIES TIMEOUT 600)
# TCOPM at beta -75: the clock starts 60 min of sim before the maneuver (the cold solve), which flies 93 min
set_tests_properties(graph.tcopm PROPERTIES TIMEOUT 900)
# The bad day (test_faults.py): SIGKILL / SIGSTOP of real services at 40 % of a 30-min eigenaxis maneuver, each case
# on its own domain (FAULT_DOMAINS); about 1 min wall each.
foreach(case kill_actuator kill_planner kill_ephemeris kill_thermal kill_actuator_and_planner
             stop_actuator stop_planner stop_ephemeris stop_thermal hang_actuator hang_planner thermal_kill_alarm
             kill_planner_while_planning)
  add_test(NAME faults.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.py ${case}
                   --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
  set_tests_properties(faults.${case} PROPERTIES LABELS integration TIMEOUT 310 PROCESSORS 2)
endforeach()
# The same kills during an OPM flight: 30 min of sim time to orbit noon, the solve, 93 min of flight (WATCHDOG_OPM_S)
foreach(case opm_kill_planner opm_kill_actuator)
  add_test(NAME faults.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.py ${case}
                   --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
  set_tests_properties(faults.${case} PROPERTIES LABELS integration TIMEOUT 450 PROCESSORS 2)
endforeach()
# Memory flat over a long run with a command every simulated 10 min (2 h and 24 h of sim time). The 2-h one runs in
# the suite (~85 s wall); the 24-h one carries the label "soak", excluded from the default test preset (ctest -L soak).
add_test(NAME faults.soak_2h COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.py soak_2h
                                     --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(faults.soak_2h PROPERTIES LABELS integration TIMEOUT 900 PROCESSORS 2)
add_test(NAME faults.soak_24h COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.py soak_24h
                                      --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(faults.soak_24h PROPERTIES LABELS soak TIMEOUT 43200 PROCESSORS 2)
# Pipelined lockstep flies the same run as strict lockstep (test_lockstep.py): the graph twice, ~1 min wall each.
add_test(NAME lockstep.pipeline_same_run
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_lockstep.py pipeline_same_run
                 --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(lockstep.pipeline_same_run PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
# The flight recorder in the real graph (test_recorder.py): a 40-min frozen-sun flight recorded, exported and
# re-screened offline against the live alarm; then a kill -9 of the recorder mid-run (~2 min wall).
add_test(NAME recorder.record_export
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_recorder.py record_export
                 --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(recorder.record_export PROPERTIES LABELS integration TIMEOUT 450 PROCESSORS 2)
# A recorder slowed by fault injection paces the lockstep clock instead of losing samples (~1 min wall).
add_test(NAME recorder.paced
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_recorder.py paced
                 --bin-dir $<TARGET_FILE_DIR:gnc-ephemeris> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(recorder.paced PROPERTIES LABELS integration TIMEOUT 450 PROCESSORS 2)
