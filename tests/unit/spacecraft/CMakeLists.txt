gnc_unit_test(spacecraft_tests
  rigid_body_test.cpp
  environment_torque_test.cpp
  autodiff_test.cpp
  thrusters_test.cpp
  controller_test.cpp
  actuator_sim_test.cpp
  actuator_sim_snapshot_test.cpp)
target_link_libraries(spacecraft_tests PRIVATE gnc_spacecraft)
