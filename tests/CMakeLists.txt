# Unit tests mirror common/; integration tests run the real executables.
function(gnc_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gnc_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(tools)
