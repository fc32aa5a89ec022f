gnc_unit_test(frames_tests lvlh_test.cpp euler_test.cpp attitude_arg_test.cpp)
target_link_libraries(frames_tests PRIVATE gnc_frames)
