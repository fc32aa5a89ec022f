add_executable(paths_tests data_dir_test.cpp)
target_link_libraries(paths_tests PRIVATE gnc_paths GTest::gtest_main)
gnc_warnings(paths_tests)
gtest_discover_tests(paths_tests PROPERTIES LABELS unit)
