# The project PKI: keys, certificates, signed governance and permissions generated from the topology (no DDS).
add_test(NAME security.pki COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_pki.py --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(security.pki PROPERTIES LABELS integration TIMEOUT 300)
