# deploy/gnc-launch against fake services (fake_service.py, test_graph.json) and a fake liveliness monitor
# (fake_monitor.py): Python only, nothing to compile. One file per concern, sharing launcher_box.py.
function(gnc_launcher_tests file)
  foreach(case IN LISTS ARGN)
    add_test(NAME launcher.${case} COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py ${case})
    set_tests_properties(launcher.${case} PROPERTIES LABELS integration TIMEOUT 120)
  endforeach()
endfunction()
gnc_launcher_tests(test_launcher logs restart sigterm mid_restart launcher_killed shm_sweep straggler run_after state_dir)
gnc_launcher_tests(test_launcher_hang hang monitor_restart)
gnc_launcher_tests(test_launcher_config config_error rt_priority bad_graph bad_monitor default_graph host_placement)
