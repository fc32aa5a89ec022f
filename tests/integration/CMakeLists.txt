# Integration tests run the real executables.
add_executable(analyze_cli_tests analyze_cli_test.cpp)
target_link_libraries(analyze_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(analyze_cli_tests PRIVATE GNC_ANALYZE="$<TARGET_FILE:gnc-analyze>")
add_dependencies(analyze_cli_tests gnc-analyze)
gnc_warnings(analyze_cli_tests)
gtest_discover_tests(analyze_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
add_subdirectory(launcher)
add_subdirectory(rendezvous)
