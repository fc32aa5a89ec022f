# The project PKI: keys, certificates, signed governance and permissions generated from the topology (no DDS).
add_test(NAME security.pki COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_pki.py --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.pki PROPERTIES LABELS integration TIMEOUT 300)
# On the real secured graph (test_bus_security.py, one domain each): outsiders (no credentials, another CA's
# identity, the read-only viewer; ~50 s wall), restarts (authentication after SIGKILL restarts on two fresh starts;
# ~50 s), insecure (the explicit --insecure mode flies, says so on health, is invisible to secured peers; ~10 s).
# fuzz (forged samples and ground commands from a test identity; ~3 min wall) needs the test-only gnc-test-forger.
foreach(case outsiders restarts insecure fuzz)
  add_test(NAME security.${case} COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bus_security.py ${case}
                                         --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
  set_tests_properties(security.${case} PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
endforeach()
set_tests_properties(security.fuzz PROPERTIES TIMEOUT 600)
