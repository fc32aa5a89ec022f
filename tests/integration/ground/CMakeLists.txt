# gnc-ground / gnc-analyze command lines without a graph (test_ground_cli.py). "empty" listens on domain 91, where
# no test starts services; "transports" starts one service beside each tool on domain 92 (replay: 199); "resend"
# runs the recorder alone on domain 113.
foreach(case typo empty usage options offline transports resend)
  add_test(NAME ground_cli.${case}
           COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_ground_cli.py ${case} --bin-dir $<TARGET_FILE_DIR:gnc-ground>)
  set_tests_properties(ground_cli.${case} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()
