# The project PKI: keys, certificates, signed governance and permissions generated from the topology (no DDS).
add_test(NAME security.pki COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_pki.py --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.pki PROPERTIES LABELS integration TIMEOUT 300)
# Outsiders on the real secured graph: no credentials, another CA's identity, the read-only viewer (~70 s wall).
add_test(NAME security.outsiders COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bus_security.py outsiders
                                        --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.outsiders PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
