# Discovery across hosts through Fast DDS discovery servers, shown with two network namespaces the test makes
# (test_discovery_server.py; root, as CI runs). One private domain per case.
find_program(GNC_FAST_DISCOVERY_SERVER NAMES fast-discovery-server REQUIRED)  # Debian fastdds-tools
set(domain 109)
foreach(case relay secured)
  add_test(NAME multihost.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_discovery_server.py ${case}
                   --bin-dir ${CMAKE_BINARY_DIR}/bin --domain ${domain})
  set_tests_properties(multihost.${case} PROPERTIES LABELS integration TIMEOUT 120)
  math(EXPR domain "${domain} + 1")
endforeach()
# The secured graph split over a flight and a ground namespace (test_two_hosts.py, over tests/integration/graph's
# harness): about 2 min wall; a lockstep graph keeps about two cores busy.
add_test(NAME multihost.two_hosts
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_two_hosts.py two_hosts
                 --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
set_tests_properties(multihost.two_hosts PROPERTIES LABELS integration TIMEOUT 450 PROCESSORS 2)
