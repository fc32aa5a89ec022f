# deploy/graph/topology.json against the services' code and docs/architecture.md: Python only.
foreach(case docs code)
  add_test(NAME topology.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_topology.py ${case}
                   --bin-dir $<TARGET_FILE_DIR:gnc-ground> --repo ${PROJECT_SOURCE_DIR})
  set_tests_properties(topology.${case} PROPERTIES LABELS integration TIMEOUT 180)
endforeach()
