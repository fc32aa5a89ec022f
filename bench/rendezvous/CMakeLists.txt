# Rendezvous planner benchmarks (issue 4 item 6): search of a seed case, constrained optimum over 72 h at 1°.
add_executable(bench_rendezvous rendezvous_bench.cpp)
target_link_libraries(bench_rendezvous PRIVATE gnc_rendezvous gnc_rendezvous_case benchmark::benchmark)
target_compile_definitions(bench_rendezvous PRIVATE GNC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
gnc_warnings(bench_rendezvous)
