# Actuator simulator core throughput (issue 3 target: the graph at >= 2000 ticks/s).
gnc_benchmark(bench_spacecraft actuator_sim_bench.cpp)
target_link_libraries(bench_spacecraft PRIVATE gnc_planning_eigenaxis)
