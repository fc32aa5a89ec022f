gnc_unit_test(math_tests rotation_test.cpp)
target_link_libraries(math_tests PRIVATE gnc_math)
