# Rendezvous planner tests (issue 4 item 5). Seed cases live in tests/data/rendezvous.
gnc_unit_test(rendezvous_test
  linear_model_test.cpp
  solve_test.cpp
  seed_tables_test.cpp
  search_test.cpp
  split_test.cpp
  bounds_test.cpp
  optimum_test.cpp
  optimum_caps_test.cpp
  optimum_altitude_test.cpp
  propagate_test.cpp
  finite_burn_test.cpp
  optimum_solvers_test.cpp
  retarget_test.cpp
  case_file_test.cpp)
target_link_libraries(rendezvous_test PRIVATE gnc_rendezvous gnc_rendezvous_case nlohmann_json::nlohmann_json)
target_compile_definitions(rendezvous_test PRIVATE GNC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
