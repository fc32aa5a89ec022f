add_executable(paths_tests data_dir_test.cpp)
target_link_libraries(paths_tests PRIVATE gnc_paths GTest::gtest_main)
# The test (never a program) knows the trees, to check what the staged data directory resolves to.
target_compile_definitions(paths_tests PRIVATE GNC_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GNC_TEST_BUILD_DIR="${PROJECT_BINARY_DIR}")
gnc_warnings(paths_tests)
gtest_discover_tests(paths_tests PROPERTIES LABELS unit)
