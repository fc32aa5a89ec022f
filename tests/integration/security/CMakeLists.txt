# The project PKI: keys, certificates, signed governance and permissions generated from the topology (no DDS).
add_test(NAME security.pki COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_pki.py --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.pki PROPERTIES LABELS integration TIMEOUT 300)
# Outsiders on the real secured graph: no credentials, another CA's identity, the read-only viewer (~70 s wall).
add_test(NAME security.outsiders COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bus_security.py outsiders
                                        --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.outsiders PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
# Authentication after SIGKILL restarts and fresh starts of the secured graph (~2 min wall).
add_test(NAME security.restarts COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bus_security.py restarts
                                      --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.restarts PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
# The explicit insecure mode: the graph flies, says so on every health sample, and is invisible to secured peers.
add_test(NAME security.insecure COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bus_security.py insecure
                                      --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.insecure PROPERTIES LABELS integration TIMEOUT 200 PROCESSORS 2)
