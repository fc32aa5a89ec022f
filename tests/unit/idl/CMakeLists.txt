gnc_unit_test(idl_tests roundtrip_test.cpp)
target_link_libraries(idl_tests PRIVATE gnc_idl)
