# gnc-rendezvous-planner through gnc-ground rendezvous, against gnc-analyze rendezvous (same core, same F).
add_test(NAME rendezvous.service
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_rendezvous_service.py
                 --planner $<TARGET_FILE:gnc-rendezvous-planner> --ground $<TARGET_FILE:gnc-ground>
                 --analyze $<TARGET_FILE:gnc-analyze> --data ${PROJECT_SOURCE_DIR}/tests/data/rendezvous
                 --profiles ${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml --domain 93)
set_tests_properties(rendezvous.service PROPERTIES LABELS integration TIMEOUT 300)
# The request budgets: point budget, CPU-time cap, bounded queue, cancel on shutdown (~40 s wall).
add_test(NAME rendezvous.budgets
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_rendezvous_budgets.py
                 --planner $<TARGET_FILE:gnc-rendezvous-planner> --ground $<TARGET_FILE:gnc-ground>
                 --data ${PROJECT_SOURCE_DIR}/tests/data/rendezvous --domain 94)
set_tests_properties(rendezvous.budgets PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
# kill -9 with requests in hand: they are answered after the restart; one killed three times is given up (~40 s).
add_test(NAME rendezvous.restart
         COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_rendezvous_restart.py
                 --planner $<TARGET_FILE:gnc-rendezvous-planner> --ground $<TARGET_FILE:gnc-ground>
                 --analyze $<TARGET_FILE:gnc-analyze> --data ${PROJECT_SOURCE_DIR}/tests/data/rendezvous --domain 118)
set_tests_properties(rendezvous.restart PROPERTIES LABELS integration TIMEOUT 300 PROCESSORS 2)
