# Bus latency (issue 3, item 7): gnc::AttitudeCommand ping-pong between two processes, one-way = RTT/2.
add_executable(bench_bus_latency bench_bus_latency.cpp)
target_link_libraries(bench_bus_latency PRIVATE gnc_runtime)
gnc_warnings(bench_bus_latency)
