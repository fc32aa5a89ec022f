# deploy/gnc-launch against fake services (fake_service.py, test_graph.json) and a fake liveliness monitor
# (fake_monitor.py): Python only, nothing to compile.
foreach(case logs restart sigterm mid_restart launcher_killed shm_sweep straggler
             run_after rt_priority bad_graph default_graph
             state_dir config_error hang monitor_restart bad_monitor)
  add_test(NAME launcher.${case} COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_launcher.py ${case})
  set_tests_properties(launcher.${case} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()
