gnc_unit_test(planning_tests
  maneuver_profile_test.cpp
  eigenaxis_test.cpp
  eigenaxis_closed_loop_test.cpp)
target_link_libraries(planning_tests PRIVATE gnc_planning_eigenaxis)
gnc_unit_test(planning_optimal_tests
  optimal/opm_test.cpp
  optimal/tcopm_test.cpp)
target_link_libraries(planning_optimal_tests PRIVATE gnc_planning_optimal)
gnc_unit_test(planning_dispersion_tests
  optimal/dispersion_test.cpp
  optimal/batch_records_test.cpp)
target_link_libraries(planning_dispersion_tests PRIVATE gnc_planning_optimal)
